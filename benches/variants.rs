//! Criterion: one frame of each variant of the frame graph (spot colonnade and stained glass,
//! `lavapipe` profile at 128x72), submit to finished GPU work, on whatever adapter wgpu finds.

use criterion::{criterion_group, criterion_main, Criterion};
use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use std::path::Path;

const SIZE: [f64; 2] = [128.0, 72.0];

fn variants(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let profile = ParamSet::profile(&root.join("graphs/profiles.ron"), "lavapipe")
        .unwrap_or_else(|e| panic!("{e}"))
        .with("screen.w", SIZE[0])
        .with("screen.h", SIZE[1]);
    let mut gpu = None;
    let mut group = c.benchmark_group("frame_128x72");
    group.sample_size(10);
    for scene_name in ["spot_colonnade", "stained_glass"] {
        let scene = epigraph_scene::load(&root.join(format!("graphs/scenes/{scene_name}.ron")))
            .unwrap_or_else(|e| panic!("{e}"));
        for name in ["brute_force", "epipolar_no_trees", "epipolar"] {
            let variant = Variant::by_name(name).unwrap_or_else(|e| panic!("{e}"));
            let spec = FrameSpec {
                params: profile.clone(),
                ..FrameSpec::new(root, variant)
            };
            let plan = spec.compile(&scene).unwrap_or_else(|e| panic!("{e}"));
            let gpu = gpu.get_or_insert_with(|| {
                open_gpu(plan.features).unwrap_or_else(|e| panic!("benches need an adapter: {e}"))
            });
            let mut driver = FrameDriver::new(gpu, &scene, &spec).unwrap_or_else(|e| panic!("{e}"));
            group.bench_function(format!("{scene_name}/{name}"), |b| {
                b.iter(|| driver.run_frame().unwrap_or_else(|e| panic!("{e}")))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, variants);
criterion_main!(benches);
