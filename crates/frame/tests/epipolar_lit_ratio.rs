//! The epipolar high-quality sampling with the whole pipeline running (shadow map, trees, depth
//! breaks, march, interpolation, unwarp) against the CPU f64 quadrature, on every pixel: the
//! shipped unshadowed scenes above a black floor that ends the rays, so nothing casts a
//! shadow into the medium and the reference is the unshadowed integral up to the floor.
//! Error per lit channel: |render - reference| / max(reference, 1e-3 of the image peak).
//!
//! `EPIGRAPH_ERROR_MAPS=<dir>` writes each scene's error map there as a PNG (red: too bright,
//! green: too dark, full at 1e-2); `EPIGRAPH_ROOT=<dir>` renders with the graphs and shaders
//! under that directory instead of this repository's (to measure another version);
//! `EPIGRAPH_SET=name=value,...` overrides profile parameters (e.g. `initial_step=1`).

use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_passes_scatter::reference::{inscatter, pixel_ray};
use epigraph_resources::{save_png, Readback, ToneMap};
use epigraph_scene::primitive::{Primitive, Shape};
use epigraph_scene::Scene;
use glam::DVec3;
use std::path::PathBuf;

/// Every pixel of the measured size (160 x 90 in the test profile's optimised build).
const SIZE: [u32; 2] = [160, 90];

/// Bounds every scene must meet over every pixel, the floor's included: the median and the
/// 99th percentile.
const MAX_MEDIAN: f64 = 1e-3;
const MAX_P99: f64 = 1e-2;
/// Largest inscattering outside a spot cone, as a fraction of the image peak.
const MAX_OUTSIDE: f64 = 1e-3;

/// Floor of the relative error's denominator, as a fraction of the image peak.
const FLOOR_SHARE: f64 = 1e-3;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Where the graphs and shaders come from.
fn render_root() -> PathBuf {
    std::env::var_os("EPIGRAPH_ROOT").map_or_else(repo, PathBuf::from)
}

/// A shipped unshadowed scene with a black floor at y = 0 below the camera and the light.
fn floor_scene(name: &str) -> Scene {
    let path = repo().join(format!("graphs/scenes/{name}.ron"));
    let mut scene = epigraph_scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    scene.primitives.push(Primitive {
        shape: Shape::Plane {
            normal: DVec3::Y,
            offset: 0.0,
        },
        albedo: DVec3::ZERO,
    });
    scene
}

fn render(scene: &Scene) -> Readback {
    let root = render_root();
    let params = ParamSet::profile(&root.join("graphs/profiles.ron"), "high_quality")
        .unwrap_or_else(|e| panic!("{e}"))
        .with("screen.w", f64::from(SIZE[0]))
        .with("screen.h", f64::from(SIZE[1]));
    let params = overrides(params);
    let variant = Variant::by_name("epipolar").unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root, variant);
    spec.params = params;
    let plan = spec.compile(scene).unwrap_or_else(|e| panic!("{e}"));
    let gpu = open_gpu(plan.features).unwrap_or_else(|e| panic!("no GPU adapter: {e}"));
    let mut driver = FrameDriver::new(&gpu, scene, &spec).unwrap_or_else(|e| panic!("{e}"));
    driver.run_frame().unwrap_or_else(|e| panic!("{e}"));
    driver.inscatter().unwrap_or_else(|e| panic!("{e}"))
}

/// `EPIGRAPH_SET`'s parameter values over `params`.
fn overrides(mut params: ParamSet) -> ParamSet {
    let set = std::env::var("EPIGRAPH_SET").unwrap_or_default();
    for pair in set.split(',').filter(|p| !p.is_empty()) {
        let (name, value) = pair
            .split_once('=')
            .unwrap_or_else(|| panic!("EPIGRAPH_SET: {pair:?} is not name=value"));
        let value: f64 = value
            .parse()
            .unwrap_or_else(|e| panic!("EPIGRAPH_SET: {pair:?}: {e}"));
        params = params.with(name, value);
    }
    params
}

/// The CPU reference's inscattering per pixel, RGB, and whether the pixel's ray ends on the
/// floor.
fn reference(scene: &Scene) -> Vec<(DVec3, bool)> {
    let mut out = Vec::with_capacity((SIZE[0] * SIZE[1]) as usize);
    for y in 0..SIZE[1] {
        for x in 0..SIZE[0] {
            let ray = pixel_ray(scene, [x, y], SIZE);
            out.push((inscatter(scene, None, &ray, 1e-7), ray.hit));
        }
    }
    out
}

/// What one scene measured.
struct Figures {
    median: f64,
    p99: f64,
    /// The 99th percentile over pixels whose ray does not end on the floor.
    p99_open: f64,
    /// The brightest pixel's render and reference (the light's own pixel when on screen).
    at_peak: (f64, f64),
    /// Largest rendered channel where the reference is dark, over the peak.
    outside: f64,
    /// Pixels dark in the reference, and of those the ones the render lights.
    dark: usize,
    leaks: usize,
}

fn measure(name: &str, render: &Readback, reference: &[(DVec3, bool)]) -> Figures {
    let rgb =
        |i: usize| DVec3::from_array(std::array::from_fn(|c| f64::from(render.data[i * 4 + c])));
    let (mut peak, mut brightest) = (0.0, 0);
    for (i, (want, _)) in reference.iter().enumerate() {
        if want.max_element() > peak {
            (peak, brightest) = (want.max_element(), i);
        }
    }
    let floor = FLOOR_SHARE * peak;
    let (mut errors, mut open, mut map) =
        (Vec::new(), Vec::new(), vec![0.0f32; reference.len() * 4]);
    let (mut outside, mut dark, mut leaks) = (0.0f64, 0, 0);
    for (i, &(want, hit)) in reference.iter().enumerate() {
        let got = rgb(i);
        if want.max_element() <= 0.0 {
            dark += 1;
            let lit = got.max_element().max(0.0) / peak;
            leaks += usize::from(lit > 0.0);
            outside = outside.max(lit);
        }
        let mut signed = 0.0f64;
        for c in 0..3 {
            if want[c] > 0.0 || got[c] > 0.0 {
                let e = (got[c] - want[c]) / want[c].max(floor);
                errors.push(e.abs());
                if !hit {
                    open.push(e.abs());
                }
                signed = if e.abs() > signed.abs() { e } else { signed };
            }
        }
        map[i * 4] = signed.max(0.0) as f32;
        map[i * 4 + 1] = (-signed).max(0.0) as f32;
        map[i * 4 + 3] = 1.0;
    }
    save_map(name, map);
    Figures {
        median: quantile(&mut errors, 0.5),
        p99: quantile(&mut errors, 0.99),
        p99_open: quantile(&mut open, 0.99),
        at_peak: (rgb(brightest).max_element(), peak),
        outside,
        dark,
        leaks,
    }
}

/// The `q` quantile of `values` (sorted in place).
fn quantile(values: &mut [f64], q: f64) -> f64 {
    values.sort_by(f64::total_cmp);
    values[((values.len() - 1) as f64 * q).round() as usize]
}

fn save_map(name: &str, data: Vec<f32>) {
    let Some(dir) = std::env::var_os("EPIGRAPH_ERROR_MAPS") else {
        return;
    };
    let image = Readback {
        width: SIZE[0],
        height: SIZE[1],
        layers: 1,
        channels: 4,
        data,
    };
    let path = PathBuf::from(dir).join(format!("{name}_floor_error.png"));
    save_png(&image, &path, ToneMap::Clamp { exposure: 100.0 }).unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn high_quality_above_a_floor_is_close_to_the_quadrature() {
    let mut failures = Vec::new();
    for name in [
        "unshadowed_point",
        "unshadowed_spot",
        "unshadowed_directional",
    ] {
        let scene = floor_scene(name);
        let f = measure(name, &render(&scene), &reference(&scene));
        println!(
            "{name:<24} median {:.2e}  p99 {:.2e} (off the floor {:.2e})  outside the light {:.2e} of the peak ({} of {} dark pixels lit)  brightest pixel {:.4} vs {:.4}",
            f.median, f.p99, f.p99_open, f.outside, f.leaks, f.dark, f.at_peak.0, f.at_peak.1
        );
        if f.median > MAX_MEDIAN || f.p99 > MAX_P99 || f.outside > MAX_OUTSIDE || f.leaks > 0 {
            failures.push(name);
        }
        // The spot scene must have pixels outside the cone for the leak check to mean anything.
        if name == "unshadowed_spot" && f.dark < 1000 {
            failures.push("unshadowed_spot (too few pixels outside the cone)");
        }
    }
    assert!(failures.is_empty(), "over the bounds: {failures:?}");
}
