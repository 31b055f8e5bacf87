//! What wgpu reports while a plan's resources are created comes back as an error value, and
//! the executor keeps running its previous plan.
//!
//! What each test checks:
//! - `a_texture_the_device_refuses_is_an_error_and_the_old_plan_runs_on`: a plan compiled
//!   against limits larger than the device's (so the compiler lets a 2D texture one texel wider
//!   than the device allows through) fails `rebuild` with wgpu's message, not a panic; the
//!   executor then runs a frame of its old plan and reads the known texels back

mod common;

use common::{executor, gpu, graph_path, plan, ramp, Shade};
use epigraph_graph::{load_and_compile_with, Limits, ParamSet};

#[test]
fn a_texture_the_device_refuses_is_an_error_and_the_old_plan_runs_on() {
    let small = plan("known.ron", &[]);
    let mut ex = executor(&small);
    let device_max = gpu().device.limits().max_texture_dimension_2d;
    let mut lenient = Limits::from(&gpu().device.limits());
    lenient.max_texture_dimension_2d = device_max * 2;
    let wide = ParamSet::default()
        .with("w", f64::from(device_max) + 1.0)
        .with("h", 1.0);
    let too_wide = load_and_compile_with(&graph_path("known.ron"), &wide, &lenient).unwrap();
    let err = ex.rebuild(&too_wide).unwrap_err().to_string();
    assert!(
        err.starts_with("wgpu error during creating the plan's textures and buffers: "),
        "{err}"
    );
    ex.set_uniform("shade", &Shade::new(2.0, 1.0)).unwrap();
    ex.run_frame().unwrap();
    let out = ex.read_f32("final").unwrap();
    assert_eq!(out.width, 16);
    assert_eq!(out.data[4 * (3 + 16 * 2)], ramp(3, 2) * 2.0 + 1.0);
}
