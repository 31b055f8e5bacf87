//! Per-frame CPU cost of recording: a 20-pass graph (ten compute + fullscreen stages, the
//! size of epipolar.ron) and epipolar.ron itself at a small size with placeholder imports.

use criterion::{criterion_group, criterion_main, Criterion};
use epigraph_graph::plan::{Placement, Plan, ResourceDesc};
use epigraph_graph::{load_and_compile, ParamSet};
use epigraph_resources::{Executor, Gpu, GpuRequest};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Binds a host resource of the declared shape to every live import.
fn placeholder_imports(gpu: &Gpu, plan: &Plan, ex: &mut Executor) {
    for r in plan
        .resources
        .iter()
        .filter(|r| r.placement == Placement::Imported)
    {
        match &r.desc {
            ResourceDesc::Texture(t) => {
                let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
                    label: Some(&r.name),
                    size: wgpu::Extent3d {
                        width: t.size[0],
                        height: t.size[1],
                        depth_or_array_layers: t.size[2],
                    },
                    mip_level_count: t.mip_level_count,
                    sample_count: 1,
                    dimension: t.dimension,
                    format: t.format,
                    usage: t.usage,
                    view_formats: &[],
                });
                ex.import_texture(&r.name, texture)
                    .expect("placeholder texture");
            }
            ResourceDesc::Buffer(b) => {
                let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some(&r.name),
                    size: b.size,
                    usage: b.usage,
                    mapped_at_creation: false,
                });
                ex.import_buffer(&r.name, buffer)
                    .expect("placeholder buffer");
            }
        }
    }
}

fn bench_graph(
    c: &mut Criterion,
    gpu: &Gpu,
    (label, timing): (&str, bool),
    graph: &Path,
    params: ParamSet,
    shaders: &Path,
) {
    let plan = load_and_compile(graph, &params).unwrap_or_else(|e| panic!("{e}"));
    let mut ex = Executor::new(gpu, &plan, shaders).unwrap_or_else(|e| panic!("{e}"));
    placeholder_imports(gpu, &plan, &mut ex);
    ex.set_timing(timing);
    let passes = plan.passes.len();
    c.bench_function(&format!("record {label} ({passes} passes)"), |b| {
        b.iter(|| ex.record_frame().expect("record"))
    });
}

fn record(c: &mut Criterion) {
    let gpu = Gpu::new(&GpuRequest {
        features: wgpu::Features::FLOAT32_FILTERABLE,
        ..Default::default()
    })
    .unwrap_or_else(|e| panic!("{e}"));
    let shaders = root().join("tests/shaders");
    let chain = root().join("benches/graphs/chain.ron");
    bench_graph(
        c,
        &gpu,
        ("chain.ron timed", true),
        &chain,
        ParamSet::default(),
        &shaders,
    );
    bench_graph(
        c,
        &gpu,
        ("chain.ron untimed", false),
        &chain,
        ParamSet::default(),
        &shaders,
    );
    let small = ParamSet::default()
        .with("screen.w", 256.0)
        .with("screen.h", 144.0)
        .with("slices", 64.0)
        .with("samples", 64.0)
        .with("shadow.size", 128.0);
    let repo = root().join("../..");
    let epipolar = repo.join("graphs/epipolar.ron");
    let shaders = repo.join("shaders");
    bench_graph(
        c,
        &gpu,
        ("epipolar.ron timed", true),
        &epipolar,
        small.clone(),
        &shaders,
    );
    bench_graph(
        c,
        &gpu,
        ("epipolar.ron untimed", false),
        &epipolar,
        small,
        &shaders,
    );
}

criterion_group!(benches, record);
criterion_main!(benches);
