//! The unshadowed pass against the brute-force march on the three scenes nothing shadows and
//! on the colonnade with `casts_shadows: false` (96 x 54, the lavapipe profile): per channel,
//! |render - reference| / max(reference, 1e-3 x peak), its median and 99th percentile over
//! every pixel. The march telescopes to the same table differences, so most channels agree to
//! the last bit of the rgba16float result. Figures print with `--nocapture`.

mod plan_support;

use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::{Gpu, Readback};
use epigraph_scene::Scene;
use plan_support::{root, scene};

const SIZE: [u32; 2] = [96, 54];

/// Bounds on the median and the 99th percentile of the relative error: measured 0 and 0 (max
/// 6.9e-3, at the spot cone's edge); one rgba16float step is 2^-10 = 9.8e-4 relative.
const MEDIAN: f64 = 1e-3;
const P99: f64 = 2e-3;

/// The colonnade with a light that casts no shadows: surfaces and medium lit by the cone alone.
fn colonnade_without_shadows() -> Scene {
    let path = root().join("graphs/scenes/spot_colonnade.ron");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    let line = "intensity: 900.0,";
    assert!(text.contains(line), "{}: no `{line}`", path.display());
    let edited = text.replacen(line, &format!("{line} casts_shadows: false,"), 1);
    epigraph_scene::parse(&path, &edited).unwrap_or_else(|e| panic!("{e}"))
}

fn spec(variant: &str) -> FrameSpec {
    let variant = Variant::by_name(variant).unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), variant);
    spec.params = ParamSet::profile(&root().join("graphs/profiles.ron"), "lavapipe")
        .unwrap_or_else(|e| panic!("{e}"))
        .with("screen.w", f64::from(SIZE[0]))
        .with("screen.h", f64::from(SIZE[1]));
    spec
}

/// A device with the features `variant`'s plan of an unshadowed scene needs.
fn gpu_for(variant: &str) -> Gpu {
    let plan = spec(variant)
        .compile(&scene("unshadowed_point"))
        .unwrap_or_else(|e| panic!("{e}"));
    open_gpu(plan.features).unwrap_or_else(|e| panic!("no GPU adapter: {e}"))
}

fn render(gpu: &Gpu, scene: &Scene, variant: &str) -> (Readback, Vec<String>) {
    let mut driver = FrameDriver::new(gpu, scene, &spec(variant)).unwrap_or_else(|e| panic!("{e}"));
    driver.run_frame().unwrap_or_else(|e| panic!("{e}"));
    let passes = driver
        .plan()
        .passes
        .iter()
        .map(|p| p.name.clone())
        .collect();
    (driver.radiance().unwrap_or_else(|e| panic!("{e}")), passes)
}

/// The value at rank `q` (nearest rank) of sorted `v`.
fn quantile(v: &[f64], q: f64) -> f64 {
    v[((q * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1]
}

/// Per-channel relative errors of `image` against `reference`, sorted.
fn relative_errors(image: &Readback, reference: &Readback) -> Vec<f64> {
    let rgb = |r: &Readback| -> Vec<f64> {
        r.data
            .chunks(r.channels as usize)
            .flat_map(|t| t[..3].iter().map(|&v| f64::from(v)))
            .collect()
    };
    let (a, b) = (rgb(image), rgb(reference));
    let peak = b.iter().copied().fold(0.0, f64::max);
    let mut errors: Vec<f64> = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).abs() / y.max(1e-3 * peak))
        .collect();
    errors.sort_by(f64::total_cmp);
    errors
}

#[test]
fn the_unshadowed_pass_matches_brute_force() {
    let gpu = gpu_for("epipolar");
    for (name, pass, s) in [
        (
            "unshadowed_point",
            "scatter/unshadowed_point",
            scene("unshadowed_point"),
        ),
        (
            "unshadowed_spot",
            "scatter/unshadowed_point",
            scene("unshadowed_spot"),
        ),
        (
            "unshadowed_directional",
            "scatter/unshadowed_directional",
            scene("unshadowed_directional"),
        ),
        (
            "colonnade, no shadows",
            "scatter/unshadowed_point",
            colonnade_without_shadows(),
        ),
    ] {
        let (reference, _) = render(&gpu, &s, "brute_force");
        let (image, passes) = render(&gpu, &s, "epipolar");
        assert!(passes.iter().any(|p| p == pass), "{name}: {passes:?}");
        assert!(passes.iter().any(|p| p == "camera_unshadowed"), "{name}");
        let peak = reference.data.iter().copied().fold(0.0f32, f32::max);
        assert!(peak > 0.0, "{name}: a black reference");
        let errors = relative_errors(&image, &reference);
        assert_eq!(errors.len(), (SIZE[0] * SIZE[1] * 3) as usize);
        let (median, p99) = (quantile(&errors, 0.5), quantile(&errors, 0.99));
        let max = errors[errors.len() - 1];
        println!("{name:<24} relative error: median {median:.2e}, p99 {p99:.2e}, max {max:.2e}");
        assert!(median <= MEDIAN, "{name}: median {median:e}");
        assert!(p99 <= P99, "{name}: p99 {p99:e}");
    }
}

/// Unshadowed scene `name` with a small box far below the camera's view and outside the
/// light's frustum (for the sun, its shadow falls below anything a view ray reaches): the
/// scene has a shadow caster, so every method reads a shadow map, and the map shadows nothing.
fn with_a_hidden_caster(name: &str) -> Scene {
    let path = root().join(format!("graphs/scenes/{name}.ron"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    let line = "shadow: (size: 256),";
    assert!(text.contains(line), "{}: no `{line}`", path.display());
    let hidden = "primitives: [Box(center: (0.0, -25.0, 0.0), half_size: (0.1, 0.1, 0.1), \
                  albedo: (0.5, 0.5, 0.5))],";
    let edited = text.replacen(line, &format!("{hidden} {line}"), 1);
    epigraph_scene::parse(&path, &edited).unwrap_or_else(|e| panic!("{e}"))
}

/// The froxel grid and the march without a shadow map render, bit for bit, what they render
/// reading a shadow map that shadows nothing.
#[test]
fn the_froxel_grid_and_the_march_without_a_shadow_map_render_what_an_empty_one_gives() {
    let gpu = gpu_for("froxel");
    for name in [
        "unshadowed_point",
        "unshadowed_spot",
        "unshadowed_directional",
    ] {
        let (open, hidden) = (scene(name), with_a_hidden_caster(name));
        for variant in ["froxel", "froxel_temporal", "march", "march_half"] {
            let (image, passes) = render(&gpu, &open, variant);
            let (shadowed, shadowed_passes) = render(&gpu, &hidden, variant);
            assert!(
                !passes.iter().any(|p| p.starts_with("shadow_map")),
                "{passes:?}"
            );
            assert!(
                shadowed_passes.iter().any(|p| p == "shadow_map"),
                "{shadowed_passes:?}"
            );
            let lit = image.data.iter().filter(|&&v| v > 0.0).count();
            assert!(
                lit > image.data.len() / 8,
                "{name} / {variant}: a dark frame"
            );
            let differ = image
                .data
                .iter()
                .zip(&shadowed.data)
                .filter(|(a, b)| a != b)
                .count();
            println!(
                "{name} {variant}: {differ} of {} values differ",
                image.data.len()
            );
            assert_eq!(differ, 0, "{name} / {variant}");
        }
    }
}
