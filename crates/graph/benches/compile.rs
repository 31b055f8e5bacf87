//! Parsing + compiling `graphs/epipolar.ron` (goal: under 1 ms), and compiling alone.

use criterion::{criterion_group, criterion_main, Criterion};
use epigraph_graph::{compile, load, load_str, ParamSet};
use std::hint::black_box;
use std::path::Path;

fn bench(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../graphs/epipolar.ron");
    let src = std::fs::read_to_string(&path).expect("graphs/epipolar.ron");
    let params = ParamSet::default();
    c.bench_function("parse+compile epipolar.ron", |b| {
        b.iter(|| {
            let desc = load_str(&path, black_box(&src)).expect("loads");
            compile(&desc, &params).expect("compiles")
        })
    });
    c.bench_function("ron parse epipolar.ron", |b| {
        b.iter(|| {
            epigraph_graph::source::parse_ron::<epigraph_graph::schema::GraphFile>(
                &path,
                black_box(&src),
            )
            .expect("parses")
        })
    });
    c.bench_function("source map epipolar.ron", |b| {
        b.iter(|| epigraph_graph::source::SourceMap::build(black_box(&src)))
    });
    let desc = load(&path).expect("loads");
    c.bench_function("compile epipolar.ron", |b| {
        b.iter(|| compile(black_box(&desc), &params).expect("compiles"))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
