//! CPU cost of a frame on the host's side: `prepare_frame` + `encode_frame` into an encoder
//! (uniform upload, cached-pass decision, bindings, recording, timestamp resolve), for
//! long_chain.ron (201 passes, the largest graph here), chain.ron (21) and epipolar.ron at a
//! small size with placeholder imports. Nothing is submitted: the GPU's time is not in it.

#[path = "common/mod.rs"]
mod common;

use criterion::{criterion_group, criterion_main, Criterion};
use epigraph_graph::ParamSet;
use epigraph_resources::Gpu;
use std::path::Path;

fn bench_graph(
    c: &mut Criterion,
    gpu: &Gpu,
    (label, timing): (&str, bool),
    graph: &Path,
    params: &ParamSet,
    shaders: &Path,
) {
    let mut ex = common::executor(gpu, graph, params, shaders);
    ex.set_timing(timing);
    let passes = ex.plan().passes.len();
    c.bench_function(&format!("prepare+encode {label} ({passes} passes)"), |b| {
        b.iter(|| {
            let mut encoder = gpu.device.create_command_encoder(&Default::default());
            ex.prepare_frame().expect("prepare");
            ex.encode_frame(&mut encoder).expect("encode");
            encoder.finish()
        })
    });
}

fn record(c: &mut Criterion) {
    let gpu = common::gpu();
    let root = common::root();
    let shaders = root.join("tests/shaders");
    let none = ParamSet::default();
    for graph in ["long_chain.ron", "chain.ron"] {
        let path = root.join("benches/graphs").join(graph);
        for (label, timing) in [("timed", true), ("untimed", false)] {
            let label = format!("{graph} {label}");
            bench_graph(c, &gpu, (&label, timing), &path, &none, &shaders);
        }
    }
    let small = ParamSet::default()
        .with("screen.w", 256.0)
        .with("screen.h", 144.0)
        .with("slices", 64.0)
        .with("samples", 64.0)
        .with("shadow.size", 128.0);
    let repo = root.join("../..");
    let epipolar = repo.join("graphs/epipolar.ron");
    let shaders = repo.join("shaders");
    for (label, timing) in [
        ("epipolar.ron timed", true),
        ("epipolar.ron untimed", false),
    ] {
        bench_graph(c, &gpu, (label, timing), &epipolar, &small, &shaders);
    }
}

criterion_group!(benches, record);
criterion_main!(benches);
