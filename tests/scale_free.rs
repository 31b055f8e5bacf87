//! The same scene (two analytic ones and a glTF room) at a tenth, once and ten times its size
//! (camera, geometry, light, medium and far plane scaled together, `Scene::scaled`) is the
//! same image: epipolar high-quality
//! sampling against brute force at 160 x 90 reads the same PSNR within 0.5 dB at every
//! scale, so no criterion of the technique depends on the scene's units. Figures print with
//! `--nocapture`.

use epigraph_frame::metrics::compare;
use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::{Gpu, Readback};
use epigraph_scene::Scene;
use std::path::PathBuf;

const SIZE: [u32; 2] = [160, 90];
const SCALES: [f64; 3] = [0.1, 1.0, 10.0];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scene(name: &str) -> Scene {
    let path = root().join(format!("graphs/scenes/{name}.ron"));
    epigraph_scene::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// High-quality sampling with a 1024^2 shadow map, which the brute force ray-casts in
/// seconds on a software rasteriser.
fn params() -> ParamSet {
    ParamSet::profile(&root().join("graphs/profiles.ron"), "high_quality")
        .unwrap_or_else(|e| panic!("{e}"))
        .with("screen.w", f64::from(SIZE[0]))
        .with("screen.h", f64::from(SIZE[1]))
        .with("shadow.size", 1024.0)
        .with("minmax_res", 1024.0)
}

fn render(gpu: &Gpu, scene: &Scene, variant: &str) -> Readback {
    let variant = Variant::by_name(variant).unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), variant);
    spec.params = params();
    let mut driver = FrameDriver::new(gpu, scene, &spec).unwrap_or_else(|e| panic!("{e}"));
    driver.run_frame().unwrap_or_else(|e| panic!("{e}"));
    driver.radiance().unwrap_or_else(|e| panic!("{e}"))
}

fn gpu(scene: &Scene) -> Gpu {
    let variant = Variant::by_name("epipolar").unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), variant);
    spec.params = params();
    let plan = spec.compile(scene).unwrap_or_else(|e| panic!("{e}"));
    open_gpu(plan.features).unwrap_or_else(|e| panic!("no GPU adapter for the scale test: {e}"))
}

#[test]
fn a_scene_scaled_by_a_tenth_or_ten_keeps_its_image_error() {
    let names = ["point_room", "sun_occluders", "room_low_sun"];
    let gpu = gpu(&scene(names[0]));
    for name in names {
        let base = scene(name);
        let mut figures = Vec::new();
        let mut epipolar = Vec::new();
        for s in SCALES {
            let scaled = base.scaled(s).unwrap_or_else(|e| panic!("{e}"));
            let brute = render(&gpu, &scaled, "brute_force");
            let epi = render(&gpu, &scaled, "epipolar");
            let m = compare(&epi, &brute).expect("same size");
            println!(
                "{name:<16} scale {s:>4}: PSNR {:.2} dB against brute force",
                m.psnr_db
            );
            assert!(m.psnr_db.is_finite(), "{name} at {s}: {m:?}");
            figures.push(m.psnr_db);
            epipolar.push(epi);
        }
        let (lo, hi) = figures
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &p| {
                (lo.min(p), hi.max(p))
            });
        assert!(
            hi - lo <= 0.5,
            "{name}: PSNR {figures:?} spreads {:.2} dB",
            hi - lo
        );
        // The images themselves agree: the same samples break and the same pixels are fixed up.
        for (s, epi) in SCALES.iter().zip(&epipolar) {
            let m = compare(epi, &epipolar[1]).expect("same size");
            println!(
                "{name:<16} scale {s:>4} against scale 1: PSNR {:.1} dB",
                m.psnr_db
            );
            assert!(
                m.psnr_db >= 60.0,
                "{name} at {s}: {:.1} dB from scale 1",
                m.psnr_db
            );
        }
    }
}
