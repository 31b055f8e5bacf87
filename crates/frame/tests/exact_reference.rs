//! The brute-force reference on the three unshadowed scenes against an f64 quadrature of the
//! single-scattering integral written here, independent of the table and of the CPU
//! reference: every pixel at 160 x 90, the light's own pixels included. Figures print with
//! `--nocapture`; docs/changelog.md records them.
//!
//! Relative error of a pixel: the largest over the channels lit in either image of
//! |render - quadrature| / max(quadrature, 1e-3 x the quadrature image's peak).

use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::{Gpu, Readback};
use epigraph_scene::light::LightKind;
use epigraph_scene::medium::{Medium, Phase};
use epigraph_scene::Scene;
use glam::DVec3;
use std::f64::consts::PI;
use std::path::PathBuf;
use std::sync::OnceLock;

const SIZE: [u32; 2] = [160, 90];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn scene(name: &str) -> Scene {
    epigraph_scene::load(&root().join(format!("graphs/scenes/{name}.ron")))
        .unwrap_or_else(|e| panic!("{e}"))
}

fn params(profile: &str) -> ParamSet {
    ParamSet::profile(&root().join("graphs/profiles.ron"), profile)
        .unwrap_or_else(|e| panic!("{e}"))
        .with("screen.w", f64::from(SIZE[0]))
        .with("screen.h", f64::from(SIZE[1]))
}

fn gpu() -> &'static Gpu {
    static GPU: OnceLock<Gpu> = OnceLock::new();
    GPU.get_or_init(|| {
        open_gpu(wgpu::Features::FLOAT32_FILTERABLE | wgpu::Features::FLOAT32_BLENDABLE)
            .unwrap_or_else(|e| panic!("no GPU adapter for the frame test: {e}"))
    })
}

/// The variant's inscattering readback for `scene` under `profile`.
fn render(scene: &Scene, variant: &str, profile: &str) -> Readback {
    let mut driver =
        FrameDriver::new(gpu(), scene, &spec(variant, profile)).unwrap_or_else(|e| panic!("{e}"));
    driver.run_frame().unwrap_or_else(|e| panic!("{e}"));
    driver.inscatter().unwrap_or_else(|e| panic!("{e}"))
}

fn spec(variant: &str, profile: &str) -> FrameSpec {
    let variant = Variant::by_name(variant).unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), variant);
    spec.params = params(profile);
    spec
}

// ---- The medium, as docs/technique.md section 1 defines it. ----

fn mie_phase(phase: Phase, cos: f64) -> f64 {
    match phase {
        Phase::Isotropic => 1.0 / (4.0 * PI),
        Phase::HenyeyGreenstein(g) => {
            let d = 1.0 + g * g - 2.0 * g * cos;
            (1.0 - g * g) / (4.0 * PI * d * d.sqrt())
        }
        Phase::CornetteShanks(g) => {
            let d = 1.0 + g * g - 2.0 * g * cos;
            3.0 * (1.0 - g * g) / (8.0 * PI * (2.0 + g * g)) * (1.0 + cos * cos) / (d * d.sqrt())
        }
    }
}

/// beta_R p_R(cos) + beta_M p_M(cos).
fn scattering(m: &Medium, cos: f64) -> DVec3 {
    m.rayleigh * (3.0 / (16.0 * PI) * (1.0 + cos * cos))
        + DVec3::splat(m.mie * mie_phase(m.mie_phase, cos))
}

// ---- The quadrature. ----

/// Adaptive Simpson on [a, b] until the two-panel estimate changes by less than `tol`.
fn simpson(f: &dyn Fn(f64) -> DVec3, a: f64, b: f64, tol: f64) -> DVec3 {
    fn step(
        f: &dyn Fn(f64) -> DVec3,
        (a, fa): (f64, DVec3),
        (m, fm): (f64, DVec3),
        (b, fb): (f64, DVec3),
        whole: DVec3,
        tol: f64,
        depth: u32,
    ) -> DVec3 {
        let (lm, rm) = (0.5 * (a + m), 0.5 * (m + b));
        let (flm, frm) = (f(lm), f(rm));
        let left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
        let right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
        let change = left + right - whole;
        if depth == 0 || change.abs().max_element() <= 15.0 * tol {
            return left + right + change / 15.0;
        }
        step(f, (a, fa), (lm, flm), (m, fm), left, 0.5 * tol, depth - 1)
            + step(f, (m, fm), (rm, frm), (b, fb), right, 0.5 * tol, depth - 1)
    }
    let m = 0.5 * (a + b);
    let (fa, fm, fb) = (f(a), f(m), f(b));
    let whole = (b - a) / 6.0 * (fa + 4.0 * fm + fb);
    step(f, (a, fa), (m, fm), (b, fb), whole, tol, 40)
}

/// Unit direction through the centre of `pixel` (top-left origin).
fn pixel_dir(scene: &Scene, pixel: [u32; 2]) -> DVec3 {
    let c = &scene.camera;
    let x = (f64::from(pixel[0]) + 0.5) / f64::from(SIZE[0]) * 2.0 - 1.0;
    let y = 1.0 - (f64::from(pixel[1]) + 0.5) / f64::from(SIZE[1]) * 2.0;
    let tan = (0.5 * c.fov_y).tan();
    let aspect = f64::from(SIZE[0]) / f64::from(SIZE[1]);
    let forward = (c.target - c.position).normalize();
    let right = forward.cross(c.up).normalize();
    let up = right.cross(forward);
    (forward + right * (x * tan * aspect) + up * (y * tan)).normalize()
}

/// A spot light's apex, unit axis and cosine of its half-angle; `None` for other lights.
fn spot(scene: &Scene) -> Option<(DVec3, DVec3, f64)> {
    match scene.light.kind {
        LightKind::Spot {
            position: apex,
            target: aim,
            cone_half_angle: half,
        } => Some((apex, (aim - apex).normalize(), half.cos())),
        _ => None,
    }
}

/// Whether the light lights p: a spot light inside its cone and between its shadow near and
/// far planes (outside its frustum a spot light lights nothing); a point light everywhere.
fn lit(scene: &Scene, p: DVec3) -> bool {
    spot(scene).is_none_or(|(apex, axis, cos)| {
        let d = p - apex;
        let depth = d.dot(axis);
        depth >= cos * d.length() && depth >= scene.light.near && depth <= scene.light.far
    })
}

/// Distances in (0, length) where a spot light's cone or depth planes cut the ray.
fn spot_cuts(scene: &Scene, dir: DVec3, length: f64) -> Vec<f64> {
    let Some((position, axis, cos)) = spot(scene) else {
        return Vec::new();
    };
    let o = scene.camera.position - position;
    let cos2 = cos * cos;
    let (dv, ov) = (dir.dot(axis), o.dot(axis));
    // (o + s v) . axis = depth for each depth plane; the cone's quadratic for its sides.
    let mut cuts: Vec<f64> = [scene.light.near, scene.light.far]
        .iter()
        .map(|depth| (depth - ov) / dv)
        .collect();
    let a = dv * dv - cos2;
    let b = 2.0 * (ov * dv - cos2 * o.dot(dir));
    let c = ov * ov - cos2 * o.dot(o);
    let disc = b * b - 4.0 * a * c;
    if disc >= 0.0 {
        let q = -0.5 * (b + b.signum() * disc.sqrt());
        cuts.extend([q / a, c / q]);
    }
    cuts.retain(|s| s.is_finite() && *s > 0.0 && *s < length);
    cuts
}

/// I integral_lo^hi exp(-beta (r + s)) P_sigma(cos) / r^2 ds in theta = atan((s - t0) / h),
/// where dx / r^2 = dtheta / h leaves a smooth, bounded integrand even as h -> 0.
fn point_piece(scene: &Scene, light: DVec3, dir: DVec3, lo: f64, hi: f64) -> DVec3 {
    let m = &scene.medium;
    let beta = m.extinction();
    let to_light = light - scene.camera.position;
    let t0 = to_light.dot(dir);
    let h = (to_light - dir * t0).length();
    let f = |theta: f64| {
        let (sin, cos) = theta.sin_cos();
        let s = t0 + h * sin / cos;
        let r = h / cos;
        scene.light.radiance * (-beta * (r + s)).exp() * scattering(m, -sin) / h
    };
    let (a, b) = (((lo - t0) / h).atan(), ((hi - t0) / h).atan());
    let rough = simpson(&f, a, b, f64::INFINITY).abs().max_element();
    simpson(&f, a, b, 1e-10 * rough.max(1e-300))
}

/// The inscattering of the ray through `pixel`, traced to the far distance.
fn quadrature(scene: &Scene, pixel: [u32; 2]) -> DVec3 {
    let dir = pixel_dir(scene, pixel);
    let length = scene.camera.far;
    let m = &scene.medium;
    let beta = m.extinction();
    let light = match scene.light.kind {
        LightKind::Directional { direction, .. } => {
            // Same phase angle everywhere: the integral of exp(-beta s) in closed form.
            let attenuated = (DVec3::ONE - (-beta * length).exp()) / beta;
            return scene.light.radiance * scattering(m, dir.dot(-direction)) * attenuated;
        }
        LightKind::Point { position, .. } | LightKind::Spot { position, .. } => position,
    };
    let mut ends = vec![0.0, length];
    ends.extend(spot_cuts(scene, dir, length));
    ends.sort_by(f64::total_cmp);
    ends.windows(2)
        .filter(|w| w[1] > w[0] && lit(scene, scene.camera.position + dir * (0.5 * (w[0] + w[1]))))
        .map(|w| point_piece(scene, light, dir, w[0], w[1]))
        .sum()
}

// ---- The comparison. ----

/// Median, 99th percentile and maximum relative error over the pixels lit in either image,
/// and the pixel of the maximum.
fn errors(image: &Readback, exact: &[DVec3]) -> (f64, f64, f64, [u32; 2]) {
    let peak = exact.iter().map(|v| v.max_element()).fold(0.0, f64::max);
    let mut all = Vec::new();
    let mut worst = (0.0, [0, 0]);
    for y in 0..SIZE[1] {
        for x in 0..SIZE[0] {
            let want = exact[(y * SIZE[0] + x) as usize];
            let got = image.texel(x, y);
            let mut e: Option<f64> = None;
            for c in 0..3 {
                let g = f64::from(got[c]);
                if want[c] > 0.0 || g != 0.0 {
                    let rel = (g - want[c]).abs() / want[c].max(1e-3 * peak);
                    e = Some(e.map_or(rel, |v| v.max(rel)));
                }
            }
            if let Some(e) = e {
                if e > worst.0 {
                    worst = (e, [x, y]);
                }
                all.push(e);
            }
        }
    }
    all.sort_by(f64::total_cmp);
    let at = |q: f64| all[((all.len() - 1) as f64 * q).round() as usize];
    (at(0.5), at(0.99), worst.0, worst.1)
}

fn exact_image(scene: &Scene) -> Vec<DVec3> {
    (0..SIZE[1])
        .flat_map(|y| (0..SIZE[0]).map(move |x| [x, y]))
        .map(|p| quadrature(scene, p))
        .collect()
}

fn measure(name: &str, variant: &str, profile: &str) -> (f64, f64, f64) {
    let s = scene(name);
    let exact = exact_image(&s);
    let image = render(&s, variant, profile);
    let (median, p99, max, at) = errors(&image, &exact);
    println!(
        "{name} {variant} ({profile}): median {median:.2e}, p99 {p99:.2e}, max {max:.2e} at {at:?}"
    );
    (median, p99, max)
}

fn brute_force_is_exact(name: &str) {
    let (median, _, max) = measure(name, "brute_force", "high_quality");
    assert!(max <= 1e-2, "{name}: max relative error {max:e}");
    assert!(median <= 5e-4, "{name}: median relative error {median:e}");
}

#[test]
fn brute_force_point_light_matches_quadrature() {
    brute_force_is_exact("unshadowed_point");
}

#[test]
fn brute_force_spot_light_matches_quadrature() {
    brute_force_is_exact("unshadowed_spot");
}

#[test]
fn brute_force_directional_light_matches_quadrature() {
    brute_force_is_exact("unshadowed_directional");
}

/// The epipolar variant at `high_quality` on the same scenes and metric. With nothing to shadow
/// its plan is the per-pixel unshadowed pass, so this measures that pass and its f16 result;
/// `epipolar_lit_ratio` measures the full pipeline above a floor.
#[test]
fn epipolar_high_quality_against_quadrature() {
    for name in [
        "unshadowed_point",
        "unshadowed_spot",
        "unshadowed_directional",
    ] {
        let (median, p99, _) = measure(name, "epipolar", "high_quality");
        assert!(median <= 1e-3, "{name}: median relative error {median:e}");
        assert!(p99 <= 1e-2, "{name}: p99 relative error {p99:e}");
    }
}

/// The camera 80 m from the point light, beyond its 30 m far plane, where a fly camera can
/// take it: loaded from a file, and moved there from the shipped view by `set_view`, the brute
/// force still matches the quadrature. The table's range follows the light's distance; at
/// twice the far plane, the range it had, rays reached past its end (max 1.7e-2).
#[test]
fn brute_force_with_the_light_beyond_the_far_plane_matches_quadrature() {
    let path = root().join("graphs/scenes/unshadowed_point.ron");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    let (from, to) = ("position: (0.0, 1.0, 8.0),", "position: (0.0, 1.0, 80.0),");
    assert!(text.contains(from), "the camera's line moved");
    let far =
        epigraph_scene::parse(&path, &text.replacen(from, to, 1)).unwrap_or_else(|e| panic!("{e}"));
    let exact = exact_image(&far);
    let mut flown = FrameDriver::new(
        gpu(),
        &scene("unshadowed_point"),
        &spec("brute_force", "high_quality"),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    flown
        .set_view(&far.camera, &far.light)
        .unwrap_or_else(|e| panic!("{e}"));
    flown.run_frame().unwrap_or_else(|e| panic!("{e}"));
    let flown = flown.inscatter().unwrap_or_else(|e| panic!("{e}"));
    for (how, image) in [
        ("loaded", render(&far, "brute_force", "high_quality")),
        ("flown", flown),
    ] {
        let (median, p99, max, at) = errors(&image, &exact);
        println!("light beyond the far plane, {how}: median {median:.2e}, p99 {p99:.2e}, max {max:.2e} at {at:?}");
        assert!(max <= 1e-2, "{how}: max relative error {max:e}");
        assert!(median <= 5e-4, "{how}: median relative error {median:e}");
    }
}
