//! Frames per second of the frame loop: `run_frame` (submit, wait, timestamps read at once)
//! against `submit_frame` + `poll_stats` (submitted without waiting, at most
//! FRAMES_IN_FLIGHT frames on the GPU, timestamps read frames later). The two run in
//! alternating blocks on two executors of one graph, so that both see the same machine
//! load; each round's ratio compares neighbouring blocks.
//!
//! `cargo run --release -p epigraph-resources --example frame_rate -- [ROUNDS]`

#[path = "../benches/common/mod.rs"]
mod common;

use epigraph_graph::ParamSet;
use epigraph_resources::Executor;
use std::time::Instant;

/// Frames per second of `frames` calls of `frame` on `ex`, `finish` waiting for the GPU.
fn rate(
    ex: &mut Executor,
    frames: u32,
    frame: fn(&mut Executor),
    finish: fn(&mut Executor),
) -> f64 {
    let start = Instant::now();
    for _ in 0..frames {
        frame(ex);
    }
    finish(ex);
    f64::from(frames) / start.elapsed().as_secs_f64()
}

fn blocking_frame(ex: &mut Executor) {
    ex.run_frame().expect("frame");
}

fn pipelined_frame(ex: &mut Executor) {
    ex.submit_frame().expect("frame");
    ex.poll_stats().expect("stats");
}

fn finish(ex: &mut Executor) {
    ex.finish_frames().expect("finish");
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Median blocking and pipelined rates and the median per-round ratio, over `rounds`.
fn compare(
    blocking: &mut Executor,
    pipelined: &mut Executor,
    frames: u32,
    rounds: u32,
) -> (f64, f64, f64) {
    let (mut slow, mut fast, mut ratio) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..rounds {
        let b = rate(blocking, frames, blocking_frame, finish);
        let p = rate(pipelined, frames, pipelined_frame, finish);
        slow.push(b);
        fast.push(p);
        ratio.push(p / b);
    }
    (median(slow), median(fast), median(ratio))
}

fn main() {
    let rounds = std::env::args()
        .nth(1)
        .and_then(|r| r.parse().ok())
        .unwrap_or(9);
    let gpu = common::gpu();
    println!("{}", epigraph_resources::gpu::describe(&gpu.info));
    let root = common::root();
    let shaders = root.join("tests/shaders");
    for (graph, frames) in [("chain.ron", 60), ("long_chain.ron", 12)] {
        let path = root.join("benches/graphs").join(graph);
        let new = || common::executor(&gpu, &path, &ParamSet::default(), &shaders);
        let (mut blocking, mut pipelined) = (new(), new());
        let passes = blocking.plan().passes.len();
        println!("{graph} ({passes} passes, 64x36):");
        // Warm-up: pipelines compiled, bindings built, the ring filled once.
        compare(&mut blocking, &mut pipelined, 4, 1);
        let (b, p, ratio) = compare(&mut blocking, &mut pipelined, frames, rounds);
        println!(
            "  blocking {b:.1} fps, pipelined {p:.1} fps, pipelined / blocking {ratio:.2} \
             (medians of {rounds} rounds of {frames} frames each)"
        );
    }
}
