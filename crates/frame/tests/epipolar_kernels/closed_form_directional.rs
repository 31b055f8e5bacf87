//! Directional-light frames against closed forms. A light whose shadow map is empty lights
//! every ray fully, so the inscattering of a pixel whose view ray has length S is
//! E P_sigma(cos) / beta (1 - exp(-beta S)) exactly; with the left half of the map an occluder
//! at depth 0, a ray is lit where its shadow-map u is past the middle (PCF ramps over one
//! texel), integrated numerically per pixel.

use crate::closed_form::{
    frame_error, medium, pixel_ray, pixel_ray_to, render, render_with, surface_z, uniforms, Setup,
    DIRECTION, H, SHADOW, W,
};
use epigraph_passes_scatter::phase::p_sigma;
use glam::{DVec3, Vec3};

#[test]
fn fully_lit_directional_frame_matches_the_closed_form() {
    let m = medium();
    let beta = m.extinction();
    let lit = vec![1.0; (SHADOW * SHADOW) as usize];
    // The sun behind the camera (the epipole is where the shafts converge, on screen) and
    // in front of it, on screen (the epipole is the sun itself, with its glow).
    let behind = DIRECTION.normalize();
    let in_front = Vec3::new(-0.2, 0.1, 1.0).normalize();
    // Beside: the direction to the sun has no view-z component, clip w = 0, and the
    // epipole is clamped 100 NDC units out along its direction.
    let beside = Vec3::new(1.0, -0.3, 0.0).normalize();
    // Beside, the slices are nearly parallel lines across the whole screen and the phase
    // function bends along them between initial samples 16 pixels apart: the linear
    // interpolation along slices costs 4.8e-2 there.
    let cases = [
        ("behind", behind, 1e-2),
        ("in front", in_front, 1e-2),
        ("beside", beside, 6e-2),
    ];
    for (what, direction, bound) in cases {
        let closed_form = |x, y| {
            let (v, length) = pixel_ray(x, y);
            let cos = v.dot(-direction.as_dvec3());
            p_sigma(&m, cos) * (DVec3::ONE - (-beta * length).exp()) / beta
        };
        for use_trees in [false, true] {
            let frame = render_with(&Setup {
                use_trees,
                initial_step: 16,
                light: uniforms(direction).1,
                shadow_depths: lit.clone(),
                table: None,
                glass: None,
                thin_column: None,
            });
            let err = frame_error(&frame, closed_form);
            println!(
                "fully lit, sun {what}, trees {use_trees}: largest error {err:.2e} of the peak"
            );
            assert!(err < bound, "sun {what}, trees {use_trees}: error {err}");
        }
    }
}

#[test]
fn stained_glass_tints_the_lit_frame_channel_by_channel() {
    let m = medium();
    let beta = m.extinction();
    // RGBA8 (255, 128, 64): the glass passes 1, 128/255 and 64/255 of the light.
    let tint = DVec3::new(1.0, 128.0 / 255.0, 64.0 / 255.0);
    let tinted = |x, y| {
        let (v, length) = pixel_ray(x, y);
        let cos = v.dot(-DIRECTION.normalize().as_dvec3());
        p_sigma(&m, cos) * (DVec3::ONE - (-beta * length).exp()) / beta * tint
    };
    for use_trees in [false, true] {
        let frame = render_with(&Setup {
            use_trees,
            initial_step: 16,
            light: uniforms(DIRECTION.normalize()).1,
            shadow_depths: vec![1.0; (SHADOW * SHADOW) as usize],
            table: None,
            glass: Some([255, 128, 64, 255]),
            thin_column: None,
        });
        let err = frame_error(&frame, tinted);
        println!("stained glass, trees {use_trees}: largest error {err:.2e} of the peak");
        assert!(err < 1.5e-2, "trees {use_trees}: error {err}");
    }
}

#[test]
fn half_shadowed_directional_frame_matches_the_lit_integral() {
    let m = medium();
    let beta = m.extinction();
    let (_, light, _) = uniforms(DIRECTION.normalize());
    let light_vp = light.view_proj.as_dmat4();
    // PCF visibility at u of the map whose texels x < 29 hold depth 0 (the camera, at u = 0.5,
    // is lit).
    let visibility = |u: f64| (u * SHADOW as f64 - 28.5).clamp(0.0, 1.0);
    let integral = |x, y| {
        let (v, length) = pixel_ray(x, y);
        let cos = v.dot(-DIRECTION.normalize().as_dvec3());
        let steps = 4000;
        let ds = length / steps as f64;
        let mut sum = DVec3::ZERO;
        for i in 0..steps {
            let s = (i as f64 + 0.5) * ds;
            let clip = light_vp * (v * s).extend(1.0);
            let u = clip.x / clip.w * 0.5 + 0.5;
            sum += (-beta * s).exp() * visibility(u) * ds;
        }
        p_sigma(&m, cos) * sum
    };
    let half: Vec<f32> = (0..SHADOW * SHADOW)
        .map(|i| if i % SHADOW < 29 { 0.0 } else { 1.0 })
        .collect();
    let plain = render(false, &half);
    let trees = render(true, &half);
    let (e_plain, e_trees) = (frame_error(&plain, integral), frame_error(&trees, integral));
    let lit = |x: u32, y: u32| {
        let i = ((y * W + x) * 4) as usize;
        DVec3::new(plain[i] as f64, plain[i + 1] as f64, plain[i + 2] as f64)
    };
    let e_between = frame_error(&trees, lit);
    println!(
        "half shadowed: plain {e_plain:.2e}, trees {e_trees:.2e} of the peak; \
         trees vs plain {e_between:.2e}"
    );
    assert!(e_plain < 5e-2 && e_trees < 5e-2, "{e_plain} {e_trees}");
    assert!(e_between < 5e-2, "{e_between}");
}

#[test]
fn a_column_thinner_than_the_sampling_is_fixed_up() {
    let m = medium();
    let beta = m.extinction();
    let column = 41;
    let closed_form = |x, y| {
        let (v, length) = pixel_ray_to(x, y, surface_z(x, Some(column)));
        let cos = v.dot(-DIRECTION.normalize().as_dvec3());
        p_sigma(&m, cos) * (DVec3::ONE - (-beta * length).exp()) / beta
    };
    let frame = render_with(&Setup {
        use_trees: true,
        initial_step: 16,
        light: uniforms(DIRECTION.normalize()).1,
        shadow_depths: vec![1.0; (SHADOW * SHADOW) as usize],
        table: None,
        glass: None,
        thin_column: Some(column),
    });
    // Only the column: its rays are a quarter as long, so it is far darker than its
    // neighbours; interpolated from them it would be several times too bright.
    let (mut worst, mut ratio) = (0.0f64, 0.0f64);
    for y in 0..H {
        let want = closed_form(column, y);
        let got = &frame[((y * W + column) * 4) as usize..];
        let beside = closed_form(column + 1, y);
        ratio = ratio.max(beside.y / want.y);
        for c in 0..3 {
            worst = worst.max((got[c] as f64 - want[c]).abs() / want[c]);
        }
    }
    println!(
        "thin column: largest relative error {worst:.2e}, neighbours up to {ratio:.1}x brighter"
    );
    assert!(ratio > 2.0, "{ratio}");
    assert!(worst < 2e-2, "{worst}");
    assert!(frame_error(&frame, closed_form) < 2e-2);
}
