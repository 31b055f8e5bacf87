//! The froxel grid and the per-pixel march against the brute force of the same scene and
//! shadow map, as their resolution grows: froxel 32 px x 32 slices -> 16 x 64 -> 8 x 128,
//! march 16 -> 64 -> 256 steps. The error must fall at each step and the finest setting
//! stay within its bound. Figures print with `--nocapture`; docs/changelog.md records them.
//!
//! Error: RMSE of the inscattering (radiance minus attenuated surface radiance) over the
//! brute force's peak inscattering, so one bound reads the same on a dim and a bright scene.
//!
//! Stained glass is held to the finest bound only: its glass pattern aliases with the
//! sampling, so a middle setting can land worse than a coarser one (measured: the march at
//! 16, 64, 256 steps gives 0.0068, 0.0182, 0.0012).

use epigraph_frame::metrics::compare;
use epigraph_frame::{open_gpu, FrameDriver, FrameError, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::{Gpu, Readback};
use epigraph_scene::light::LightKind;
use epigraph_scene::Scene;
use std::path::PathBuf;
use std::sync::OnceLock;

const SIZE: [u32; 2] = [128, 72];
/// One shadow map for every method and its reference.
const SHADOW_SIZE: f64 = 512.0;

/// Spot light through the colonnade, a shadowed sun, stained glass, and an unshadowed floor;
/// whether the error must fall at every step.
const SCENES: [(&str, bool); 4] = [
    ("spot_colonnade", true),
    ("sun_occluders", true),
    ("stained_glass", false),
    ("unshadowed_point_floor", true),
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn scene(name: &str) -> Scene {
    epigraph_scene::load(&root().join(format!("graphs/scenes/{name}.ron")))
        .unwrap_or_else(|e| panic!("{e}"))
}

fn gpu() -> &'static Gpu {
    static GPU: OnceLock<Gpu> = OnceLock::new();
    GPU.get_or_init(|| {
        open_gpu(wgpu::Features::FLOAT32_FILTERABLE | wgpu::Features::FLOAT32_BLENDABLE)
            .unwrap_or_else(|e| panic!("no GPU adapter for the frame test: {e}"))
    })
}

/// The inscattering of `variant` under `profile` (None: no profile).
fn inscatter(scene: &Scene, variant: &str, profile: Option<&str>) -> Readback {
    inscatter_after(scene, variant, profile, 1, &[])
}

/// The inscattering of `variant` under `profile` and `extra` overrides after `frames` frames
/// of the same view.
fn inscatter_after(
    scene: &Scene,
    variant: &str,
    profile: Option<&str>,
    frames: usize,
    extra: &[(&str, f64)],
) -> Readback {
    let mut driver = FrameDriver::new(gpu(), scene, &spec(variant, profile, extra))
        .unwrap_or_else(|e| panic!("{e}"));
    driver
        .run_frames(frames, |_| {})
        .unwrap_or_else(|e| panic!("{e}"));
    driver.inscatter().unwrap_or_else(|e| panic!("{e}"))
}

/// The frame spec of `variant` under `profile` and `extra` overrides at the test's sizes.
fn spec(variant: &str, profile: Option<&str>, extra: &[(&str, f64)]) -> FrameSpec {
    let variant = Variant::by_name(variant).unwrap_or_else(|e| panic!("{e}"));
    let mut params = ParamSet::default();
    if let Some(p) = profile {
        params = ParamSet::profile(&root().join("graphs/profiles.ron"), p)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    let mut spec = FrameSpec::new(&root(), variant);
    spec.params = extra.iter().fold(
        params
            .with("screen.w", f64::from(SIZE[0]))
            .with("screen.h", f64::from(SIZE[1]))
            .with("shadow.size", SHADOW_SIZE),
        |set, (name, value)| set.with(name, *value),
    );
    spec
}

fn peak(image: &Readback) -> f64 {
    let c = image.channels as usize;
    image
        .data
        .chunks(c)
        .flat_map(|p| p[..3].iter().map(|&v| f64::from(v)))
        .fold(0.0, f64::max)
}

/// Relative inscattering error of `variant` at each profile, per scene.
fn errors(variant: &str, profiles: [&str; 3]) -> Vec<(&'static str, bool, [f64; 3])> {
    SCENES
        .iter()
        .map(|&(name, monotone)| {
            let s = scene(name);
            let reference = inscatter(&s, "brute_force", None);
            let top = peak(&reference);
            assert!(top > 0.0, "{name}: the brute force has no inscattering");
            let e = profiles.map(|p| {
                let image = inscatter(&s, variant, Some(p));
                compare(&image, &reference).expect("same size").rmse / top
            });
            println!("{variant} {name}: {profiles:?} -> {e:.5?}");
            (name, monotone, e)
        })
        .collect()
}

fn assert_converges(variant: &str, profiles: [&str; 3], finest_bound: f64) {
    for (name, monotone, e) in errors(variant, profiles) {
        assert!(
            !monotone || (e[0] > e[1] && e[1] > e[2]),
            "{variant} {name}: the error does not fall as the resolution grows: {e:?}"
        );
        assert!(
            e[2] < finest_bound,
            "{variant} {name}: {} at {} is over {finest_bound}",
            e[2],
            profiles[2]
        );
    }
}

// Finest bounds: the worst finest figure measured over the scenes (docs/changelog.md), with
// margin. The froxel grid's floor is its cells' blur of shadow edges and of a point light's
// peak (measured 0.018 on the shadowed sun at 8 px x 128 slices).
#[test]
fn the_froxel_grid_converges_to_the_brute_force() {
    assert_converges(
        "froxel",
        ["froxel_32x32", "froxel_16x64", "froxel_8x128"],
        0.03,
    );
}

// The full-resolution march takes the brute force's visibility and density at each step:
// at 256 steps only the steps' length against a shadow-map texel is left (measured 0.0012).
#[test]
fn the_march_converges_to_the_brute_force() {
    assert_converges("march", ["march_16", "march_64", "march_256"], 0.002);
}

// Half resolution converges to its upsample's floor: edges a 2 x 2 block straddles
// (measured 0.0088 on the shadowed sun).
#[test]
fn the_half_resolution_march_converges_to_the_brute_force() {
    assert_converges("march_half", ["march_16", "march_64", "march_256"], 0.012);
}

// Jitter moves each step's sample by a per-pixel offset: the same convergence, with noise
// in place of banding at few steps; it breaks the glass's aliasing at 64 steps (measured
// 0.0043 against 0.0182 unjittered), finest 0.0012.
#[test]
fn the_jittered_march_converges_to_the_brute_force() {
    assert_converges(
        "march_jittered",
        ["march_16", "march_64", "march_256"],
        0.002,
    );
}

// The first frame of the reprojected grid has no history and samples the cells' centres: it
// is the plain grid's frame, bit for bit. Over one jitter period of a still view the blend
// averages 16 points of every cell. Along the slices only (the default) that changes little
// (measured at 16 px x 64 slices: the colonnade 0.0298 -> 0.0304, the sun 0.0393 -> 0.0384);
// across the cell too (`froxel.jitter_xy`) a shadow edge inside a cell comes out as its lit
// fraction (the colonnade 0.0298 -> 0.0252, the sun 0.0393 -> 0.0359), while where nothing
// inside a cell changes fast (the floor, the glass) the jitter only moves the point.
#[test]
fn temporal_reprojection_starts_as_the_plain_grid_and_averages_jittered_frames() {
    let profile = Some("froxel_16x64");
    for (name, _) in SCENES {
        let s = scene(name);
        let plain = inscatter(&s, "froxel", profile);
        let first = inscatter(&s, "froxel_temporal", profile);
        assert_eq!(first.data, plain.data, "{name}: the first frame differs");
        let reference = inscatter(&s, "brute_force", None);
        let top = peak(&reference);
        let error = |i: &Readback| compare(i, &reference).expect("same size").rmse / top;
        let slices = inscatter_after(&s, "froxel_temporal", profile, 16, &[]);
        let cells = inscatter_after(
            &s,
            "froxel_temporal",
            profile,
            16,
            &[("froxel.jitter_xy", 1.0)],
        );
        let e = [error(&plain), error(&slices), error(&cells)];
        println!(
            "froxel_temporal {name}: 1 frame {:.5}, 16 frames {:.5}, across the cell too {:.5}",
            e[0], e[1], e[2]
        );
        let shadowed = matches!(name, "spot_colonnade" | "sun_occluders");
        assert!(
            e[1] < 1.1 * e[0],
            "{name}: 16 frames along the slices give {e:?}"
        );
        let most = if shadowed { 0.95 } else { 1.1 };
        assert!(
            e[2] < most * e[0],
            "{name}: 16 frames across the cells give {e:?}"
        );
    }
}

// A moved camera keeps the plan (and the grid's history); a scene that needs other passes
// (the sun instead of a spot light) is refused with the parameter that differs.
#[test]
fn moving_the_scene_keeps_the_plan_and_another_light_kind_needs_one() {
    let spot = scene("spot_colonnade");
    let variant = Variant::by_name("froxel_temporal").unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), variant);
    spec.params = ParamSet::default()
        .with("screen.w", f64::from(SIZE[0]))
        .with("screen.h", f64::from(SIZE[1]));
    let mut driver = FrameDriver::new(gpu(), &spot, &spec).unwrap_or_else(|e| panic!("{e}"));
    driver.run_frame().unwrap_or_else(|e| panic!("{e}"));
    let mut moved = spot.clone();
    moved.camera.position.x += 0.5;
    driver
        .set_scene(gpu(), &moved)
        .unwrap_or_else(|e| panic!("{e}"));
    driver.run_frame().unwrap_or_else(|e| panic!("{e}"));
    let err = driver
        .set_scene(gpu(), &scene("sun_occluders"))
        .unwrap_err()
        .to_string();
    assert_eq!(
        err,
        "the scene's `directional_light` changes from 0 to 1: that needs another plan \
         (recompile instead of moving the scene)"
    );
}

// Reprojection follows the camera alone: after a moved light (through `set_scene` or
// `set_view`) the reprojected grid's frame is a first frame of the moved scene, bit for bit,
// where blending with the settled history would show the old light's shafts; after a moved
// camera the history is kept.
#[test]
fn a_moved_light_starts_the_history_over_and_a_moved_camera_keeps_it() {
    let profile = Some("froxel_16x64");
    let spot = scene("spot_colonnade");
    let mut lit = spot.clone();
    let LightKind::Spot { position, .. } = &mut lit.light.kind else {
        panic!("the colonnade's light is a spot light");
    };
    position.x += 0.3;
    let mut looked = spot.clone();
    looked.camera.position.x += 0.05;
    // The frame after 16 settled frames and then `moved`.
    let after = |moved: &dyn Fn(&mut FrameDriver) -> Result<(), FrameError>| {
        let mut driver = FrameDriver::new(gpu(), &spot, &spec("froxel_temporal", profile, &[]))
            .unwrap_or_else(|e| panic!("{e}"));
        driver
            .run_frames(16, |_| {})
            .unwrap_or_else(|e| panic!("{e}"));
        moved(&mut driver).unwrap_or_else(|e| panic!("{e}"));
        driver.run_frame().unwrap_or_else(|e| panic!("{e}"));
        driver.inscatter().unwrap_or_else(|e| panic!("{e}")).data
    };
    let first_lit = inscatter(&lit, "froxel_temporal", profile).data;
    let by_scene = after(&|d| d.set_scene(gpu(), &lit));
    assert_eq!(by_scene, first_lit, "set_scene kept the history");
    let by_view = after(&|d| d.set_view(&lit.camera, &lit.light));
    assert_eq!(by_view, first_lit, "set_view kept the history");
    let first_looked = inscatter(&looked, "froxel_temporal", profile).data;
    let looked_at = after(&|d| d.set_scene(gpu(), &looked));
    assert_ne!(
        looked_at, first_looked,
        "a moved camera dropped the history"
    );
}
