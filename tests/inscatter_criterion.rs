//! Refinement by inscattering difference (`refine_criterion: 1`, the follow-up chapter's
//! criterion) against brute force: a spot light (the table's pass) and the sun (the closed
//! form's pass) at 160 x 90, each marching a different set of samples from the depth criterion
//! and still close to brute force. Figures print with `--nocapture`.

use epigraph_frame::metrics::compare;
use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::{Gpu, Readback};
use epigraph_scene::Scene;
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scene(name: &str) -> Scene {
    let path = root().join(format!("graphs/scenes/{name}.ron"));
    epigraph_scene::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// High-quality sampling at 160 x 90 with a 1024^2 shadow map.
fn params(criterion: f64) -> ParamSet {
    ParamSet::profile(&root().join("graphs/profiles.ron"), "high_quality")
        .unwrap_or_else(|e| panic!("{e}"))
        .with("screen.w", 160.0)
        .with("screen.h", 90.0)
        .with("shadow.size", 1024.0)
        .with("minmax_res", 1024.0)
        .with("refine_criterion", criterion)
}

fn spec(variant: &str, params: ParamSet) -> FrameSpec {
    let variant = Variant::by_name(variant).unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), variant);
    spec.params = params;
    spec
}

/// The frame's radiance, the names of its refine passes and its marched samples.
fn run(gpu: &Gpu, scene: &Scene, variant: &str, criterion: f64) -> (Readback, Vec<String>, usize) {
    let mut d = FrameDriver::new(gpu, scene, &spec(variant, params(criterion)))
        .unwrap_or_else(|e| panic!("{e}"));
    d.run_frame().unwrap_or_else(|e| panic!("{e}"));
    let refine = d
        .plan()
        .passes
        .iter()
        .map(|p| p.name.clone())
        .filter(|n| n.starts_with("scatter/refine"))
        .collect();
    let marched = if variant == "epipolar" {
        let initial = d
            .read("scatter/initial_inscatter")
            .unwrap_or_else(|e| panic!("{e}"));
        initial.data.chunks(4).filter(|t| t[3] == 1.0).count()
    } else {
        0
    };
    let radiance = d.radiance().unwrap_or_else(|e| panic!("{e}"));
    (radiance, refine, marched)
}

#[test]
fn the_inscattering_criterion_marches_its_own_samples_and_stays_close_to_brute_force() {
    let first = scene("spot_colonnade");
    let plan = spec("epipolar", params(1.0))
        .compile(&first)
        .unwrap_or_else(|e| panic!("{e}"));
    let gpu = open_gpu(plan.features).unwrap_or_else(|e| panic!("no GPU adapter: {e}"));
    for (name, pass) in [
        ("spot_colonnade", "scatter/refine_inscatter"),
        ("sun_occluders", "scatter/refine_inscatter_directional"),
    ] {
        let s = scene(name);
        let (brute, _, _) = run(&gpu, &s, "brute_force", 0.0);
        let (by_depth, depth_passes, depth_marched) = run(&gpu, &s, "epipolar", 0.0);
        let (by_light, light_passes, light_marched) = run(&gpu, &s, "epipolar", 1.0);
        assert_eq!(depth_passes, ["scatter/refine"], "{name}");
        assert_eq!(light_passes, [pass], "{name}");
        let depth = compare(&by_depth, &brute).expect("same size");
        let light = compare(&by_light, &brute).expect("same size");
        println!(
            "{name:<16} depth: {:.2} dB, {depth_marched} marched; inscattering: {:.2} dB, {light_marched} marched",
            depth.psnr_db, light.psnr_db
        );
        assert_ne!(
            depth_marched, light_marched,
            "{name}: the same samples marched"
        );
        assert!(light.psnr_db >= 55.0, "{name}: {:.2} dB", light.psnr_db);
    }
}
