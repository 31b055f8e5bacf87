//! The built-in samplers bound by name behave as documented.
//!
//! What each test checks:
//! - `built_in_samplers_filter_clamp_and_compare`: linear 0.5 between texels, point 1.0, clamp 0.0,
//!   comparison 0 inside and 1 (white border) outside the map

mod common;

use common::{executor, gpu, plan};

#[test]
fn built_in_samplers_filter_clamp_and_compare() {
    let plan = plan("samplers.ron", &[]);
    let mut ex = executor(&plan);
    let border = gpu()
        .adapter
        .features()
        .contains(wgpu::Features::ADDRESS_MODE_CLAMP_TO_BORDER);
    assert_eq!(ex.shadow_border(), border);
    ex.run_frame().unwrap();
    let r = ex.read_f32("results").unwrap().data;
    assert_eq!(r[0], 0.5, "linear_clamp halfway between texels 0 and 1");
    assert_eq!(r[1], 1.0, "point_clamp picks texel 1");
    assert_eq!(r[2], 0.0, "linear_clamp clamps to the edge");
    assert_eq!(
        r[3], 0.0,
        "reference 0.5 behind a stored depth of 0 is shadowed"
    );
    // Outside the map: lit with the white border, the edge texel's depth (0) otherwise.
    assert_eq!(
        r[4],
        if border { 1.0 } else { 0.0 },
        "outside the shadow map"
    );
}
