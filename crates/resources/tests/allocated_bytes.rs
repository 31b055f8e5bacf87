//! What the executor creates is what the compiler budgets, byte for byte: every depth format
//! it renders into (the depth-stencil ones included), mips, layers and the arena.

mod common;

use common::{executor, gpu, plan, shader_root};
use epigraph_resources::{ExecError, Executor, Gpu, GpuError, GpuRequest};
use wgpu::Features;

/// 8 x 4 texels in every test graph.
const TEXELS: u64 = 8 * 4;

#[test]
fn depth_mipped_and_layered_textures_allocate_the_planned_bytes() {
    let plan = plan("bytes_depth.ron", &[]);
    // rgba8unorm 4, depth16unorm 2, depth24plus 4, depth24plus-stencil8 4, depth32float 4
    // bytes a texel; rgba16float 8 bytes over 2 layers of 8x4 + 4x2 + 2x1 texels.
    let textures = TEXELS * (4 + 2 + 4 + 4 + 4) + 8 * 2 * (32 + 8 + 2);
    assert_eq!(plan.arena.size, 64);
    assert_eq!(plan.memory.allocated_bytes, textures + 64);
    let mut ex = executor(&plan);
    assert_eq!(ex.allocated_bytes(), plan.memory.allocated_bytes);
    // The plan runs: each depth pass drew its triangle at 0.5.
    ex.run_frame().unwrap();
    assert_eq!(ex.read_f32("d32").unwrap().texel(3, 2), [0.5]);
}

#[test]
fn depth32float_stencil8_allocates_its_planned_8_bytes_or_is_refused_by_name() {
    let plan = plan("bytes_depth_stencil.ron", &[]);
    // rgba8unorm 4, depth24plus-stencil8 4 and depth32float-stencil8 8 bytes a texel.
    assert_eq!(plan.memory.allocated_bytes, TEXELS * (4 + 4 + 8));
    let feature = Features::DEPTH32FLOAT_STENCIL8;
    let request = GpuRequest {
        features: feature,
        ..Default::default()
    };
    if gpu().adapter.features().contains(feature) {
        eprintln!("{} has depth32float_stencil8: comparing bytes", gpu());
        let device = Gpu::new(&request).unwrap();
        let mut ex = Executor::new(&device, &plan, &shader_root()).unwrap();
        assert_eq!(ex.allocated_bytes(), plan.memory.allocated_bytes);
        ex.run_frame().unwrap();
    } else {
        eprintln!("{} lacks depth32float_stencil8: checking the errors", gpu());
        let err = Executor::new(gpu(), &plan, &shader_root()).unwrap_err();
        assert!(
            matches!(&err, ExecError::MissingFeatures { missing } if missing == "depth32float_stencil8"),
            "{err}"
        );
        let err = Gpu::new(&request).unwrap_err();
        assert!(
            matches!(&err, GpuError::MissingFeatures { missing, .. } if missing == "depth32float_stencil8"),
            "{err}"
        );
    }
}
