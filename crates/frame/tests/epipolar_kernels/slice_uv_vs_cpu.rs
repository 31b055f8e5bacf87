//! Slice UV: the f32 kernel against the f64 rule for spot lights (camera inside the cone,
//! outside it, beside the apex) and a directional light.

use crate::fixture::{Frame, LIGHT_DIRECTIONAL, LIGHT_SPOT};
use crate::harness::{as_f32, f32_texture, output_texture, Harness};
use epigraph_passes_scatter::epipolar::end_points::{all_slice_ends, SliceEnds};
use epigraph_passes_scatter::epipolar::slice_uv::slice_uv;
use epigraph_passes_scatter::epipolar::EpipolarConfig;
use glam::{Mat4, Vec3, Vec4};
use wgpu::TextureFormat;

const CONFIG: EpipolarConfig = EpipolarConfig {
    width: 128,
    height: 72,
    slices: 32,
    samples: 64,
    initial_step: 16,
    epipole_density: 4,
    refine_threshold: 0.05,
    inscatter_threshold: 0.03,
};

fn spot_frame(camera: Vec3, look: Vec3) -> Frame {
    let half = std::f32::consts::FRAC_PI_6;
    let light_view = Mat4::look_to_rh(Vec3::ZERO, Vec3::NEG_Z, Vec3::Y);
    let light_proj = Mat4::perspective_rh(2.0 * half, 1.0, 0.1, 100.0);
    let view = Mat4::look_to_rh(camera, look.normalize(), Vec3::Y);
    let proj = Mat4::perspective_rh(1.0, 16.0 / 9.0, 0.1, 100.0);
    Frame {
        camera_view_proj: proj * view,
        camera_position: camera,
        light_kind: LIGHT_SPOT,
        light_view_proj: light_proj * light_view,
        light_position: Vec4::new(0.0, 0.0, 0.0, 1.0),
        light_direction: Vec4::new(0.0, 0.0, -1.0, half.cos()),
        ..Frame::screen_space(CONFIG, Vec4::W)
    }
}

fn directional_frame() -> Frame {
    let direction = Vec3::new(0.3, -1.0, 0.2).normalize();
    let light_view = Mat4::look_to_rh(Vec3::ZERO, direction, Vec3::Z);
    let light_proj = Mat4::orthographic_rh(-20.0, 20.0, -20.0, 20.0, -50.0, 50.0);
    let camera = Vec3::new(1.0, 2.0, 3.0);
    let view = Mat4::look_to_rh(camera, Vec3::new(0.2, -0.3, -1.0).normalize(), Vec3::Y);
    Frame {
        camera_view_proj: Mat4::perspective_rh(1.0, 16.0 / 9.0, 0.1, 100.0) * view,
        camera_position: camera,
        light_kind: LIGHT_DIRECTIONAL,
        light_view_proj: light_proj * light_view,
        light_position: Vec4::new(0.0, 0.0, 0.0, 0.0),
        light_direction: direction.extend(-1.0),
        ..Frame::screen_space(CONFIG, Vec4::W)
    }
}

#[test]
fn slice_uv_kernel_matches_the_f64_rule() {
    let h = Harness::new();
    let k = h.kernel("slice_uv.wgsl");
    let cases = [
        (
            "spot, camera inside",
            spot_frame(Vec3::new(0.3, -0.2, -4.0), Vec3::new(0.1, 0.1, -1.0)),
        ),
        (
            "spot, camera outside",
            spot_frame(Vec3::new(-6.0, 0.5, -3.0), Vec3::new(1.0, 0.0, -0.3)),
        ),
        (
            "spot, camera on the apex plane",
            spot_frame(Vec3::new(2.0, 0.0, 0.0), Vec3::new(-0.4, 0.1, -1.0)),
        ),
        ("directional", directional_frame()),
    ];
    for (what, frame) in cases {
        let ends = all_slice_ends(frame.light_ndc(), &CONFIG);
        let texels: Vec<f32> = ends.iter().flat_map(|e| SliceEnds::texel(*e)).collect();
        let mut binds = frame.uniforms(&k, &["epipolar", "camera", "light"]);
        binds.extend([
            (
                "slice_end_points",
                f32_texture(TextureFormat::Rgba32Float, 32, 1, &texels),
            ),
            (
                "slice_uv",
                output_texture(TextureFormat::Rgba32Float, 32, 1),
            ),
        ]);
        let out = k.run("slice_uv_main", [1, 1, 1], &binds);
        let gpu = as_f32(&out["slice_uv"]);
        let inputs = frame.slice_uv_inputs();
        let (mut origin_err, mut dir_err, mut valid) = (0.0f64, 0.0f64, 0);
        for (s, e) in ends.iter().enumerate() {
            let got = &gpu[4 * s..4 * s + 4];
            let want = e.and_then(|e| slice_uv(e.exit, &inputs));
            assert_eq!(
                got[2] != 0.0 || got[3] != 0.0,
                want.is_some(),
                "{what}: validity of slice {s}"
            );
            let Some(want) = want else { continue };
            valid += 1;
            let scale = want.origin.abs().max_element().max(1.0);
            origin_err = origin_err.max((got[0] as f64 - want.origin.x).abs() / scale);
            origin_err = origin_err.max((got[1] as f64 - want.origin.y).abs() / scale);
            // Direction in texels per step.
            let n = inputs.shadow_size as f64;
            dir_err = dir_err.max((got[2] as f64 - want.direction.x).abs() * n);
            dir_err = dir_err.max((got[3] as f64 - want.direction.y).abs() * n);
        }
        println!("{what}: {valid} valid slices, origin error {origin_err:.2e}, direction error {dir_err:.2e} texels");
        assert!(valid >= 8, "{what}: only {valid} valid slices");
        assert!(origin_err <= 1e-5, "{what}: origin off by {origin_err}");
        assert!(dir_err <= 1e-4, "{what}: direction off by {dir_err} texels");
    }
}
