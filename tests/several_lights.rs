//! Several lights in one frame (graphs/scenes/three_lights.ron: a low sun through a window, a
//! warm point light and a cool spot, all shadowed): epipolar high_quality against the brute
//! force at 320 x 180, and at 96 x 54 the lights adding up (the frame with three lights is the
//! sum of the frames with one, less the ambient light counted twice) and the other methods
//! against the brute force. Figures print with `--nocapture`.

mod plan_support;

use epigraph_frame::metrics::compare;
use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::{Gpu, Readback};
use epigraph_scene::Scene;
use plan_support::root;

fn scene() -> Scene {
    plan_support::scene("three_lights")
}

fn params(profile: &str, size: [u32; 2]) -> ParamSet {
    ParamSet::profile(&root().join("graphs/profiles.ron"), profile)
        .unwrap_or_else(|e| panic!("{e}"))
        .with("screen.w", f64::from(size[0]))
        .with("screen.h", f64::from(size[1]))
}

fn spec(variant: &str, params: &ParamSet) -> FrameSpec {
    let variant = Variant::by_name(variant).unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), variant);
    spec.params = params.clone();
    spec
}

fn render(gpu: &Gpu, scene: &Scene, variant: &str, params: &ParamSet) -> (FrameDriver, Readback) {
    let spec = spec(variant, params);
    let mut driver = FrameDriver::new(gpu, scene, &spec).unwrap_or_else(|e| panic!("{e}"));
    driver.run_frame().unwrap_or_else(|e| panic!("{e}"));
    let image = driver.radiance().unwrap_or_else(|e| panic!("{e}"));
    (driver, image)
}

fn gpu(scene: &Scene, params: &ParamSet) -> Gpu {
    let plan = spec("brute_force", params)
        .compile(scene)
        .unwrap_or_else(|e| panic!("{e}"));
    open_gpu(plan.features).unwrap_or_else(|e| panic!("no GPU adapter for the frame test: {e}"))
}

/// The same scene with one light alone (`index` into its lights).
fn only(scene: &Scene, index: usize) -> Scene {
    let mut one = scene.clone();
    one.light = *scene.light_at(index);
    one.more_lights.clear();
    one
}

#[test]
fn epipolar_takes_every_light_at_high_quality() {
    let s = scene();
    assert_eq!(s.light_count(), 3);
    let params = params("high_quality", [320, 180]);
    let gpu = gpu(&s, &params);
    let (driver, brute) = render(&gpu, &s, "brute_force", &params);
    // Each further light marches its own pass set, and no light past the scene's.
    let passes: Vec<&str> = driver
        .plan()
        .passes
        .iter()
        .map(|p| p.name.as_str())
        .collect();
    for name in ["brute/", "light_1_scatter/brute/", "light_2_scatter/brute/"] {
        assert!(
            passes.iter().any(|p| p.starts_with(name)),
            "no pass under `{name}`: {passes:?}"
        );
    }
    assert!(!passes.iter().any(|p| p.starts_with("light_3")));
    let (_, image) = render(&gpu, &s, "epipolar", &params);
    let m = compare(&image, &brute).expect("same size");
    println!(
        "three_lights epipolar high_quality 320x180: PSNR {:.2} dB",
        m.psnr_db
    );
    assert!(m.psnr_db >= 50.0, "PSNR {:.2} dB", m.psnr_db);
}

/// At 96 x 54: the brute force with three lights is the sum of its images with each light
/// alone, less the ambient light counted twice; the froxel grid and the march take the
/// three lights too.
#[test]
fn lights_add_up_for_every_method() {
    let s = scene();
    let params = params("high_quality", [96, 54]);
    let gpu = gpu(&s, &params);
    let (_, all) = render(&gpu, &s, "brute_force", &params);
    let alone: Vec<Readback> = (0..3)
        .map(|k| render(&gpu, &only(&s, k), "brute_force", &params).1)
        .collect();
    // The ambient light and nothing else: the first light with no power.
    let mut dark = only(&s, 0);
    dark.light.radiance *= 0.0;
    let (_, ambient) = render(&gpu, &dark, "brute_force", &params);
    let mut sum = ambient.clone();
    for (i, v) in sum.data.iter_mut().enumerate() {
        *v = alone.iter().map(|a| a.data[i]).sum::<f32>() - 2.0 * ambient.data[i];
    }
    let m = compare(&all, &sum).expect("same size");
    let single = compare(&all, &alone[0]).expect("same size");
    println!(
        "three lights against the sum of each alone: PSNR {:.2} dB (against the first alone {:.2} dB)",
        m.psnr_db, single.psnr_db
    );
    // Half floats round the radiance each light adds to: 60 dB, where leaving a light out
    // costs far more.
    assert!(m.psnr_db >= 60.0, "PSNR {:.2} dB", m.psnr_db);
    assert!(
        single.psnr_db < 40.0,
        "the first light alone: {:.2} dB",
        single.psnr_db
    );
    // (method, lowest PSNR against the brute force): 28.1 and 51.7 dB here (33.1 and 42.4
    // at 320x180); a light left out reads about 16 dB.
    for (variant, floor) in [("froxel", 24.0), ("march", 45.0)] {
        let (_, image) = render(&gpu, &s, variant, &params);
        let m = compare(&image, &all).expect("same size");
        println!("three_lights {variant:<7} PSNR {:.2} dB", m.psnr_db);
        assert!(m.psnr_db >= floor, "{variant}: PSNR {:.2} dB", m.psnr_db);
    }
}
