//! The epipolar pipeline against the per-pixel brute force on every shipped scene (160 x 90,
//! the high-quality sampling), min/max trees against the plain march on the same samples,
//! and inscattering in every pixel with the light on screen, off screen and behind the camera.
//! Figures print with `--nocapture`.

use epigraph_frame::metrics::{compare, ErrorMetrics};
use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::{Gpu, Readback};
use epigraph_scene::Scene;
use std::path::PathBuf;

/// The test resolution.
const SIZE: [u32; 2] = [160, 90];

const SCENES: [&str; 10] = [
    "spot_colonnade",
    "sun_occluders",
    "point_room",
    "stained_glass",
    "unshadowed_directional",
    "unshadowed_point",
    "unshadowed_spot",
    "unshadowed_directional_floor",
    "unshadowed_point_floor",
    "unshadowed_spot_floor",
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scene(name: &str) -> Scene {
    let path = root().join(format!("graphs/scenes/{name}.ron"));
    epigraph_scene::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn params(profile: &str, size: [u32; 2]) -> ParamSet {
    ParamSet::profile(&root().join("graphs/profiles.ron"), profile)
        .unwrap_or_else(|e| panic!("{e}"))
        .with("screen.w", f64::from(size[0]))
        .with("screen.h", f64::from(size[1]))
}

fn render(gpu: &Gpu, scene: &Scene, variant: &str, params: &ParamSet) -> FrameDriver {
    let variant = Variant::by_name(variant).unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), variant);
    spec.params = params.clone();
    let mut driver = FrameDriver::new(gpu, scene, &spec).unwrap_or_else(|e| panic!("{e}"));
    driver.run_frame().unwrap_or_else(|e| panic!("{e}"));
    driver
}

fn radiance(d: &FrameDriver) -> Readback {
    d.radiance().unwrap_or_else(|e| panic!("{e}"))
}

fn gpu(scene: &Scene, params: &ParamSet) -> Gpu {
    let variant = Variant::by_name("epipolar").unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), variant);
    spec.params = params.clone();
    let plan = spec.compile(scene).unwrap_or_else(|e| panic!("{e}"));
    open_gpu(plan.features).unwrap_or_else(|e| panic!("no GPU adapter for the frame test: {e}"))
}

fn brightest(image: &Readback) -> f32 {
    let rgb = image.data.chunks(4).flat_map(|t| t[..3].iter().copied());
    rgb.fold(0.0, f32::max)
}

#[test]
fn every_scene_is_close_to_brute_force_at_high_quality() {
    let params = params("high_quality", SIZE);
    let gpu = gpu(&scene(SCENES[0]), &params);
    let mut worst_psnr = f64::INFINITY;
    for name in SCENES {
        let s = scene(name);
        let brute = radiance(&render(&gpu, &s, "brute_force", &params));
        let epi = radiance(&render(&gpu, &s, "epipolar", &params));
        let m: ErrorMetrics = compare(&epi, &brute).expect("same size");
        let peak = brightest(&brute);
        println!(
            "{name:<24} RMSE {:.2e} ({:.2e} of the peak {peak:.1}), PSNR {:.1} dB, p99 {:.4}, over 1/255 {:.2}%",
            m.rmse,
            m.rmse / f64::from(peak),
            m.psnr_db,
            m.p99,
            100.0 * m.frac_over
        );
        assert!(m.psnr_db >= 42.0, "{name}: PSNR {:.2} dB", m.psnr_db);
        assert!(
            m.rmse <= 0.012 * f64::from(peak),
            "{name}: RMSE {:.3e}",
            m.rmse
        );
        // stained_glass has the largest: 0.0064 since each sample's ray ends at the nearest
        // of the four pixel depths around it (never past a surface), 0.0059 before.
        assert!(m.p99 <= 0.007, "{name}: p99 {:.4}", m.p99);
        assert!(m.frac_over <= 0.02, "{name}: {:.4} over 1/255", m.frac_over);
        worst_psnr = worst_psnr.min(m.psnr_db);
    }
    println!("lowest PSNR {worst_psnr:.1} dB");
}

#[test]
fn trees_march_exactly_what_the_plain_march_does() {
    let params = params("lavapipe", SIZE);
    let gpu = gpu(&scene(SCENES[0]), &params);
    for name in [
        "spot_colonnade",
        "sun_occluders",
        "point_room",
        "stained_glass",
    ] {
        let s = scene(name);
        let read = |variant| {
            let d = render(&gpu, &s, variant, &params);
            d.read("scatter/initial_inscatter")
                .unwrap_or_else(|e| panic!("{e}"))
        };
        let (trees, plain) = (read("epipolar"), read("epipolar_no_trees"));
        let peak = brightest(&plain);
        assert!(peak > 0.0, "{name}: nothing marched");
        // Both variants march the same samples (refinement does not depend on the trees);
        // the texels of the others are never written and read zero in both. The walk sums
        // whole sections where the plain march sums texels, so the f32 sums may round to
        // neighbouring f16 values; anything more is a wrong visibility.
        let (mut marched, mut off_by_one, mut beyond) = (0, 0, Vec::new());
        for (i, (a, b)) in trees.data.chunks(4).zip(plain.data.chunks(4)).enumerate() {
            marched += usize::from(b[3] == 1.0);
            for c in 0..3 {
                let steps = f16_steps(a[c], b[c]);
                off_by_one += usize::from(steps == 1);
                if steps > 1 && (a[c] - b[c]).abs() > 1e-3 * peak {
                    beyond.push((i, c, a[c], b[c]));
                }
            }
        }
        println!(
            "{name:<16} trees vs plain: {} channels beyond one f16 step, {off_by_one} one step \
             apart, over {marched} marched samples",
            beyond.len()
        );
        assert!(marched > 100, "{name}: {marched} marched samples");
        assert!(
            beyond.is_empty(),
            "{name}: trees differ from the plain march: {beyond:?}"
        );
        assert!(
            off_by_one * 100 <= marched,
            "{name}: {off_by_one} values one step apart"
        );
    }
}

#[test]
fn the_sample_mask_marches_exactly_what_the_work_list_does() {
    // `work_list: 0` dispatches every sample and lets non-marked ones exit (the stencil's
    // role); the list is kept because it is faster, and both must march the same samples.
    let params = params("lavapipe", SIZE);
    let s = scene("spot_colonnade");
    let gpu = gpu(&s, &params);
    let read = |p: &ParamSet| {
        render(&gpu, &s, "epipolar", p)
            .read("scatter/initial_inscatter")
            .unwrap_or_else(|e| panic!("{e}"))
    };
    let (list, mask) = (read(&params), read(&params.clone().with("work_list", 0.0)));
    let marched = list.data.chunks(4).filter(|t| t[3] == 1.0).count();
    assert!(marched > 100, "{marched} marched samples");
    assert_eq!(
        list.data, mask.data,
        "mask and list marched different samples"
    );
}

#[test]
fn every_tree_build_gives_the_same_tree_bit_for_bit() {
    // One dispatch in workgroup memory, a fragment pass per level, a compute dispatch per
    // level: the same nodes in min_max_tree_b, so the march cannot tell them apart. Six
    // levels (max_step 128) reach every copy of the fragment build's odd levels.
    let params = params("lavapipe", SIZE).with("max_step", 128.0);
    for name in ["spot_colonnade", "sun_occluders"] {
        let s = scene(name);
        let gpu = gpu(&s, &params);
        let tree = |build: f64| {
            let d = render(
                &gpu,
                &s,
                "epipolar",
                &params.clone().with("minmax_build", build),
            );
            let names: Vec<&str> = d.plan().passes.iter().map(|p| p.name.as_str()).collect();
            let bytes = d
                .read_bytes("scatter/min_max_tree_b")
                .unwrap_or_else(|e| panic!("{e}"));
            (
                bytes,
                names.iter().filter(|n| n.contains("tree_levels/")).count(),
            )
        };
        let (one_dispatch, passes_0) = tree(0.0);
        let words = one_dispatch.len() / 4;
        let r = 256;
        // Levels 1..=7 fill R - R / 128 of each row; nodes over unshadowed texels (clearance
        // 0) and invalid slices are zero too, so most, not all, are set.
        let filled = (0..words)
            .filter(|&i| i % r < r - r / 128 && one_dispatch[4 * i..4 * i + 4] != [0; 4])
            .count();
        assert!(filled * 2 > words, "{name}: {filled} of {words} nodes set");
        for (build, passes) in [(1.0, 1 + 6 + 3), (2.0, 1 + 6)] {
            let (other, count) = tree(build);
            assert_eq!(count, passes, "{name}: build {build} pass count");
            let differing = (0..words)
                .filter(|&i| one_dispatch[4 * i..4 * i + 4] != other[4 * i..4 * i + 4])
                .count();
            assert_eq!(
                differing, 0,
                "{name}: build {build} differs in {differing} nodes"
            );
        }
        assert_eq!(passes_0, 1, "{name}");
    }
}

/// `unshadowed_point_floor` (the march runs; nothing above the floor is shadowed) with its
/// light at `position` (written as in the scene file).
fn point_light_at(position: &str) -> Scene {
    let path = root().join("graphs/scenes/unshadowed_point_floor.ron");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    let light = "position: (1.0, 2.5, 0.0)";
    assert!(text.contains(light), "{}: no `{light}`", path.display());
    let moved = text.replace(light, &format!("position: {position}"));
    epigraph_scene::parse(&path, &moved).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn every_pixel_receives_inscattering_wherever_the_light_is() {
    let params = params("lavapipe", SIZE);
    let on_screen = point_light_at("(1.0, 2.5, 0.0)");
    let gpu = gpu(&on_screen, &params);
    let cases = [
        ("on screen", on_screen),
        ("off screen", point_light_at("(14.0, 2.5, 2.0)")),
        ("behind the camera", point_light_at("(0.5, 2.0, 14.0)")),
    ];
    for (place, s) in cases {
        let brute = render(&gpu, &s, "brute_force", &params);
        let epi = render(&gpu, &s, "epipolar", &params);
        let (b, e) = (brute.inscatter().unwrap(), epi.inscatter().unwrap());
        let radiance = radiance(&epi);
        let bad = radiance.data.iter().filter(|v| !v.is_finite()).count();
        assert_eq!(bad, 0, "{place}: {bad} values are NaN or infinite");
        // Nothing above the floor is shadowed: every view ray gains inscattering, so an unfilled pixel reads 0 of the
        // reference; interpolation near the epipole may err either way, not by half.
        let (mut lowest, mut highest) = (f32::INFINITY, 0.0f32);
        for (x, y) in b.data.chunks(4).zip(e.data.chunks(4)) {
            for c in 0..3 {
                assert!(
                    x[c] > 0.0,
                    "{place}: the reference has a pixel without inscattering"
                );
                lowest = lowest.min(y[c] / x[c]);
                highest = highest.max(y[c] / x[c]);
            }
        }
        println!("{place:<18} epipolar / brute force per pixel: {lowest:.3} .. {highest:.3}");
        assert!(
            lowest > 0.5,
            "{place}: a pixel has {:.0}% of its inscattering",
            100.0 * lowest
        );
        assert!(
            highest < 1.5,
            "{place}: a pixel has {:.0}% of its inscattering",
            100.0 * highest
        );
    }
}

#[test]
fn debug_views_count_the_samples_the_ray_march_listed() {
    let params = params("lavapipe", SIZE);
    let s = scene("spot_colonnade");
    let gpu = gpu(&s, &params);
    let driver = render(&gpu, &s, "epipolar", &params);
    let views =
        epigraph_frame::debug_views::debug_views(&driver, 8).unwrap_or_else(|e| panic!("{e}"));
    let c = views.counts;
    // Refinement made sample i a ray-marching sample when it is its own source (i | i << 16;
    // exact in the f32 readback for 128 samples).
    let sources = driver.read("scatter/interpolation_source").unwrap();
    let z = driver.read("scatter/epipolar_z").unwrap();
    let own = (0..128 * 128)
        .filter(|&t| z.data[t] > -1.0e29)
        .filter(|&t| sources.data[t] == ((t % 128) * 65537) as f32)
        .count();
    println!("{c:?}, {own} samples are their own source");
    assert_eq!(c.marched, own);
    assert_eq!(c.marched + c.interpolated + c.invalid, 128 * 128);
    assert_eq!(
        (views.samples_screen.width, views.samples_screen.height),
        (SIZE[0], SIZE[1])
    );
}

/// How many f16 steps apart two values read back from an f16 texture are (0 when equal).
fn f16_steps(a: f32, b: f32) -> u32 {
    if a == b {
        return 0;
    }
    let larger = a.abs().max(b.abs());
    // Spacing of normal f16 values at `larger` (subnormals: 2^-24).
    let step = (larger.log2().floor() - 10.0).exp2().max(2f32.powi(-24));
    ((a - b).abs() / step).round() as u32
}

/// Ten tree levels (a 1024^2 map, max_step 1024), past the eight the level passes were once
/// written out for: the three builds give the same nodes, with the pass counts the repeats
/// unroll to, and the walk over them marches what the plain march does.
#[test]
fn ten_tree_levels_build_alike_and_walk_as_the_plain_march() {
    let params = params("lavapipe", SIZE)
        .with("shadow.size", 1024.0)
        .with("minmax_res", 1024.0)
        .with("max_step", 1024.0);
    let s = scene("spot_colonnade");
    let gpu = gpu(&s, &params);
    let build = |b: f64| {
        render(
            &gpu,
            &s,
            "epipolar",
            &params.clone().with("minmax_build", b),
        )
    };
    let tree = |d: &FrameDriver| {
        let count = d
            .plan()
            .passes
            .iter()
            .filter(|p| p.name.contains("tree_levels/"))
            .count();
        let bytes = d
            .read_bytes("scatter/min_max_tree_b")
            .unwrap_or_else(|e| panic!("{e}"));
        (bytes, count)
    };
    let reference = build(0.0);
    let (one_dispatch, passes) = tree(&reference);
    assert_eq!(passes, 1);
    // Level 10's one node per slice, at x = R - 2: the bounds of the whole row.
    let r = 1024;
    let rows = one_dispatch.len() / 4 / r;
    let coarsest = (0..rows)
        .filter(|row| one_dispatch[4 * (row * r + r - 2)..][..4] != [0; 4])
        .count();
    assert!(
        coarsest * 2 > rows,
        "{coarsest} of {rows} slices have a level-10 node"
    );
    // Build 1: the level-1 copy, levels 2..=10 and a copy of each odd level (3, 5, 7, 9).
    for (b, want) in [(1.0, 1 + 9 + 4), (2.0, 1 + 9)] {
        let (nodes, count) = tree(&build(b));
        assert_eq!(count, want, "build {b} pass count");
        let differing = (0..one_dispatch.len() / 4)
            .filter(|&i| one_dispatch[4 * i..4 * i + 4] != nodes[4 * i..4 * i + 4])
            .count();
        assert_eq!(differing, 0, "build {b} differs in {differing} nodes");
    }
    let read = |d: &FrameDriver| {
        d.read("scatter/initial_inscatter")
            .unwrap_or_else(|e| panic!("{e}"))
    };
    let (trees, plain) = (
        read(&reference),
        read(&render(&gpu, &s, "epipolar_no_trees", &params)),
    );
    let peak = brightest(&plain);
    let beyond = trees
        .data
        .iter()
        .zip(&plain.data)
        .filter(|(a, b)| f16_steps(**a, **b) > 1 && (*a - *b).abs() > 1e-3 * peak)
        .count();
    assert_eq!(beyond, 0, "{beyond} channels differ beyond one f16 step");
}
