//! The rasterised scene passes (`raster: 1`: the primitives tessellated and drawn as meshes)
//! against the ray-cast ones they replace, on the spot colonnade and the sun's occluders at
//! 160x90 with the lavapipe profile.
//!
//! What each test checks:
//! - `rasterised_scenes_match_the_ray_cast_ones`: for the epipolar variant and the brute
//!   force, camera depth agrees on 99.5% of the pixels both hit (within 2e-4) and the final
//!   image is at least 55 dB PSNR against the ray-cast frame (measured: every hit pixel, and
//!   69-75 dB)
//! - `the_rasterised_plan_draws_and_the_ray_cast_plan_does_not`: pass names of both plans

use epigraph_frame::metrics::compare;
use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::plan::Plan;
use epigraph_graph::ParamSet;
use epigraph_resources::{Gpu, Readback};
use std::path::PathBuf;
use std::sync::OnceLock;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn gpu() -> &'static Gpu {
    static GPU: OnceLock<Gpu> = OnceLock::new();
    GPU.get_or_init(|| {
        open_gpu(wgpu::Features::FLOAT32_FILTERABLE)
            .unwrap_or_else(|e| panic!("GPU tests need an adapter: {e}"))
    })
}

/// A driver for `scene` with `variant`, rasterised or not, after one frame.
fn frame(scene: &str, variant: &str, raster: bool) -> FrameDriver {
    let root = repo();
    let scene = epigraph_scene::load(&root.join("graphs/scenes").join(scene))
        .unwrap_or_else(|e| panic!("{e}"));
    let profile = ParamSet::profile(&root.join("graphs/profiles.ron"), "lavapipe").unwrap();
    let mut spec = FrameSpec::new(&root, Variant::by_name(variant).unwrap());
    spec.params = profile
        .with("screen.w", 160.0)
        .with("screen.h", 90.0)
        .with("raster", if raster { 1.0 } else { 0.0 });
    let mut driver = FrameDriver::new(gpu(), &scene, &spec).unwrap_or_else(|e| panic!("{e}"));
    driver.run_frame().unwrap_or_else(|e| panic!("{e}"));
    driver
}

fn pass_names(plan: &Plan) -> Vec<&str> {
    plan.passes.iter().map(|p| p.name.as_str()).collect()
}

/// Of the pixels both depths hit (< 1), the fraction within `tolerance`.
fn depth_agreement(a: &Readback, b: &Readback, tolerance: f32) -> (f64, usize) {
    let both: Vec<(f32, f32)> = a
        .data
        .iter()
        .zip(&b.data)
        .map(|(x, y)| (*x, *y))
        .filter(|(x, y)| *x < 1.0 && *y < 1.0)
        .collect();
    let close = both
        .iter()
        .filter(|(x, y)| (x - y).abs() <= tolerance)
        .count();
    (close as f64 / both.len().max(1) as f64, both.len())
}

#[test]
fn rasterised_scenes_match_the_ray_cast_ones() {
    for scene in ["spot_colonnade.ron", "sun_occluders.ron"] {
        for variant in ["epipolar", "brute_force"] {
            let cast = frame(scene, variant, false);
            let drawn = frame(scene, variant, true);
            let (agree, hits) = depth_agreement(
                &drawn.read("camera_depth").unwrap(),
                &cast.read("camera_depth").unwrap(),
                2e-4,
            );
            assert!(hits > 1000, "{scene} {variant}: {hits} pixels hit");
            assert!(
                agree >= 0.995,
                "{scene} {variant}: depth agrees on {agree:.4} of {hits}"
            );
            let m = compare(&drawn.final_image().unwrap(), &cast.final_image().unwrap())
                .expect("same size");
            println!(
                "{scene} {variant}: depth within 2e-4 on {:.2}% of {hits} hit pixels, final image {:.2} dB",
                agree * 100.0,
                m.psnr_db
            );
            assert!(m.psnr_db >= 55.0, "{scene} {variant}: {:.2} dB", m.psnr_db);
        }
    }
}

#[test]
fn the_rasterised_plan_draws_and_the_ray_cast_plan_does_not() {
    let drawn = frame("spot_colonnade.ron", "epipolar", true);
    let names = pass_names(drawn.plan());
    assert!(names.contains(&"shadow_map_raster") && names.contains(&"camera_raster"));
    assert!(!names.contains(&"shadow_map") && !names.contains(&"camera"));
    let cast = frame("spot_colonnade.ron", "epipolar", false);
    let names = pass_names(cast.plan());
    assert!(names.contains(&"shadow_map") && names.contains(&"camera"));
    assert!(!names.iter().any(|n| n.ends_with("_raster")));
}
