//! Every variant of `graphs/epipolar.ron` loads on a real adapter with these kernels: the
//! executor's reflection and two-way binding checks accept every pass.

use epigraph_graph::{load_and_compile, ParamSet};
use epigraph_resources::{Executor, Gpu, GpuRequest};
use std::path::Path;

#[test]
fn every_graph_variant_binds_its_kernels() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let graph = root.join("graphs/epipolar.ron");
    let mut failures = Vec::new();
    let mut loaded = 0;
    for variant in 0..8u32 {
        let (point, trees, colored) = (variant & 1, (variant >> 1) & 1, (variant >> 2) & 1);
        let params = ParamSet::default()
            .with("screen.w", 64.0)
            .with("screen.h", 36.0)
            .with("slices", 32.0)
            .with("samples", 64.0)
            .with("shadow.size", 128.0)
            .with("table.size", 32.0)
            .with("point_light", point as f64)
            .with("spot_light", point as f64)
            .with("use_trees", trees as f64)
            .with("colored_shafts", colored as f64);
        let plan =
            load_and_compile(&graph, &params).unwrap_or_else(|e| panic!("variant {variant}: {e}"));
        let gpu = Gpu::new(&GpuRequest {
            features: plan.features,
            no_timestamps: true,
            ..Default::default()
        })
        .unwrap_or_else(|e| panic!("this GPU test needs a wgpu adapter: {e}"));
        match Executor::new(&gpu, &plan, &root.join("shaders")) {
            Ok(_) => loaded += 1,
            Err(e) => failures.push(format!(
                "point {point} trees {trees} colored {colored}: {e}"
            )),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert_eq!(loaded, 8);
}
