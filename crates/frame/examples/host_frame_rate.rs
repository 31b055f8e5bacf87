//! Frames per second of the whole frame loop for the default scene through `graphs/frame.ron`:
//! `run_frame` (submit, wait, timestamps read at once) against `submit_frame` + `poll_stats`
//! (at most FRAMES_IN_FLIGHT frames on the GPU, timestamps read frames later). The two run in
//! alternating blocks on two drivers of one plan, so both see the same machine load; each
//! round's ratio compares neighbouring blocks. Wall clock over whole blocks.
//!
//! `cargo run --release -p epigraph-frame --example host_frame_rate -- [PROFILE] [WxH] [ROUNDS] [FRAMES]`
//! (defaults: lavapipe 640x360 7 20)

#[path = "../benches/common/mod.rs"]
mod common;

use epigraph_frame::FrameDriver;
use std::time::Instant;

/// Frames per second of `frames` calls of `frame`, `finish_frames` waiting for the GPU.
fn rate(driver: &mut FrameDriver, frames: u32, frame: fn(&mut FrameDriver)) -> f64 {
    let start = Instant::now();
    for _ in 0..frames {
        frame(driver);
    }
    driver.finish_frames().expect("finish");
    f64::from(frames) / start.elapsed().as_secs_f64()
}

fn blocking(driver: &mut FrameDriver) {
    driver.run_frame().expect("frame");
}

fn pipelined(driver: &mut FrameDriver) {
    driver.submit_frame().expect("frame");
    driver.poll_stats().expect("stats");
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let mut args = std::env::args().skip(1);
    let profile = args.next().unwrap_or_else(|| "lavapipe".into());
    let size = args.next().unwrap_or_else(|| "640x360".into());
    let rounds: u32 = args.next().and_then(|r| r.parse().ok()).unwrap_or(7);
    let frames: u32 = args.next().and_then(|r| r.parse().ok()).unwrap_or(20);
    let (w, h) = size.split_once('x').expect("size as WxH");
    let screen = [w.parse().expect("width"), h.parse().expect("height")];
    let spec = common::spec("epipolar", &profile, screen);
    let (gpu, mut slow) = common::driver(&spec);
    let (_, mut fast) = common::driver(&spec);
    println!("{}", epigraph_resources::gpu::describe(&gpu.info));
    // Warm-up: pipelines compiled, caches filled.
    rate(&mut slow, 3, blocking);
    rate(&mut fast, 3, pipelined);
    let (mut b, mut p, mut ratio) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..rounds {
        let blocked = rate(&mut slow, frames, blocking);
        let piped = rate(&mut fast, frames, pipelined);
        b.push(blocked);
        p.push(piped);
        ratio.push(piped / blocked);
    }
    println!(
        "frame.ron {profile} {size} ({} passes), {rounds} rounds of {frames} frames: \
         blocking {:.2} fps, pipelined {:.2} fps, pipelined / blocking {:.3} (median of \
         per-round ratios, min {:.3}, max {:.3})",
        slow.plan().passes.len(),
        median(b),
        median(p),
        median(ratio.clone()),
        ratio.iter().copied().fold(f64::INFINITY, f64::min),
        ratio.iter().copied().fold(0.0, f64::max),
    );
}
