//! Frames per second of the frame loop at a small size (64x36): `run_frame`, which submits
//! and waits for every frame, against `submit_frame` + `poll_stats`, which submit without
//! waiting (at most FRAMES_IN_FLIGHT frames on the GPU) and read the timestamps frames later.
//! Both run in one criterion group per graph, so that their ratio comes from the same run;
//! the throughput line reads in frames per second.

#[path = "common/mod.rs"]
mod common;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use epigraph_graph::ParamSet;

fn frame_loop(c: &mut Criterion) {
    let gpu = common::gpu();
    let root = common::root();
    let shaders = root.join("tests/shaders");
    for graph in ["chain.ron", "long_chain.ron"] {
        let path = root.join("benches/graphs").join(graph);
        let new = || common::executor(&gpu, &path, &ParamSet::default(), &shaders);
        let mut group = c.benchmark_group(format!("frame loop {graph} 64x36"));
        group.throughput(Throughput::Elements(1));
        let mut blocking = new();
        group.bench_function("blocking run_frame", |b| {
            b.iter(|| blocking.run_frame().expect("frame"))
        });
        let mut pipelined = new();
        group.bench_function("pipelined submit_frame + poll_stats", |b| {
            b.iter(|| {
                pipelined.submit_frame().expect("frame");
                pipelined.poll_stats().expect("stats")
            })
        });
        pipelined.finish_frames().expect("finish");
        group.finish();
    }
}

criterion_group!(benches, frame_loop);
criterion_main!(benches);
