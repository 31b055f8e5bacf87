//! Point and spot lights: the single-scattering integral along a view ray, its semi-analytic
//! form with G(h, a) (docs/technique.md section 1) and the f64 quadrature both are checked against.

use crate::phase::p_sigma;
use crate::quadrature::{integrate, integrate_pieces};
use epigraph_scene::medium::Medium;
use glam::DVec3;
use std::f64::consts::FRAC_PI_2;

/// A view ray seen from the light: distance h from the light to the ray's line and the signed
/// coordinate of the camera along the ray, measured from the light's projection L0 onto it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayGeometry {
    /// Distance from the light to the ray's line.
    pub h: f64,
    /// Signed coordinate of the camera (x = s_c at the camera, s_c + s at distance s).
    pub s_c: f64,
}

impl RayGeometry {
    /// Geometry of the ray `origin + s dir` (dir unit) for a light at `light`.
    pub fn new(origin: DVec3, dir: DVec3, light: DVec3) -> Self {
        let t0 = (light - origin).dot(dir);
        let h = (light - (origin + dir * t0)).length();
        RayGeometry { h, s_c: -t0 }
    }
}

/// G(h, a) = integral_a^inf exp(-beta ((x - a) + r)) P_sigma(-x / r) / r^2 dx, r = sqrt(x^2 + h^2),
/// by adaptive quadrature in theta = atan(x / h) (dx / r^2 = dtheta / h keeps it bounded),
/// to a relative accuracy of about 1e-10. `h` must be > 0.
pub fn g_reference(medium: &Medium, h: f64, a: f64) -> DVec3 {
    let beta = medium.extinction();
    let f = |theta: f64| {
        let (sin, cos) = theta.sin_cos();
        let x = h * sin / cos;
        let r = h / cos;
        (-beta * ((x - a) + r)).exp() * p_sigma(medium, -sin) / h
    };
    let lo = (a / h).atan();
    let rough = integrate(f, lo, FRAC_PI_2, 1e-6 / h);
    integrate(f, lo, FRAC_PI_2, 1e-11 * rough.max_element().max(1e-300))
}

/// Inscattering of the lit segments of a ray, each `[a, b]` in distances from the camera:
/// I sum (exp(-beta (a')) G(h, s_c + a) - exp(-beta b) G(h, s_c + b)) with `g` giving G (the
/// reference or a table look-up).
pub fn inscatter_segments(
    medium: &Medium,
    intensity: DVec3,
    geometry: RayGeometry,
    segments: &[(f64, f64)],
    g: impl Fn(f64, f64) -> DVec3,
) -> DVec3 {
    let beta = medium.extinction();
    let to_infinity = |s: f64| (-beta * s).exp() * g(geometry.h, geometry.s_c + s);
    segments
        .iter()
        .map(|&(a, b)| intensity * (to_infinity(a) - to_infinity(b)))
        .sum()
}

/// The single-scattering integral of a point light at `light` along `origin + s dir` for s in
/// [0, length], by adaptive quadrature in s: I V(P) exp(-beta (r + s)) P_sigma(cos) / r^2,
/// with `visibility(P)` per channel (1 = lit) and sorted jumps `breaks` in s.
#[allow(clippy::too_many_arguments)]
pub fn inscatter_quadrature(
    medium: &Medium,
    intensity: DVec3,
    light: DVec3,
    origin: DVec3,
    dir: DVec3,
    length: f64,
    visibility: impl Fn(DVec3) -> DVec3,
    breaks: &[f64],
    tol: f64,
) -> DVec3 {
    let integrand =
        |s: f64| visibility(origin + dir * s) * integrand(medium, intensity, light, origin, dir, s);
    // The integrand peaks where the ray passes the light: split there so the peak is an end.
    let t0 = (light - origin).dot(dir);
    let mut pieces = vec![0.0];
    pieces.extend(
        breaks
            .iter()
            .copied()
            .chain([t0])
            .filter(|&t| t > 0.0 && t < length),
    );
    pieces.sort_by(f64::total_cmp);
    pieces.push(length);
    integrate_pieces(integrand, &pieces, tol)
}

/// The unshadowed integrand I exp(-beta (r + s)) P_sigma(cos) / r^2 at distance s along
/// `origin + s dir`, for a point light at `light`.
pub fn integrand(
    medium: &Medium,
    intensity: DVec3,
    light: DVec3,
    origin: DVec3,
    dir: DVec3,
    s: f64,
) -> DVec3 {
    let to_light = light - (origin + dir * s);
    let r2 = to_light.length_squared();
    let r = r2.sqrt();
    let cos = dir.dot(to_light) / r;
    intensity * (-medium.extinction() * (r + s)).exp() * p_sigma(medium, cos) / r2
}

#[cfg(test)]
mod tests {
    use super::*;
    use epigraph_scene::medium::Phase;

    fn medium() -> Medium {
        Medium {
            rayleigh: DVec3::new(0.01, 0.02, 0.04),
            mie: 0.03,
            mie_absorption: 0.0,
            mie_phase: Phase::CornetteShanks(0.76),
        }
    }

    #[test]
    fn g_reference_agrees_with_quadrature_in_x() {
        let m = medium();
        for (h, a) in [(0.3, -5.0), (2.0, 0.0), (5.0, 12.0), (0.05, -0.2)] {
            let beta = m.extinction();
            let f = |x: f64| {
                let r = (x * x + h * h).sqrt();
                (-beta * ((x - a) + r)).exp() * p_sigma(&m, -x / r) / (r * r)
            };
            // Integrate in x over a long but finite range, split at the peak x = 0.
            let breaks: Vec<f64> = [a, 0.0, 2000.0].into_iter().filter(|&t| t >= a).collect();
            let direct = integrate_pieces(f, &breaks, 1e-13);
            let g = g_reference(&m, h, a);
            let rel = ((g - direct) / direct).abs().max_element();
            assert!(rel < 1e-8, "h={h} a={a}: {g} vs {direct}");
        }
    }

    #[test]
    fn semi_analytic_form_equals_direct_integration() {
        let m = medium();
        let light = DVec3::new(1.0, 2.5, 0.0);
        let origin = DVec3::new(0.0, 1.0, 8.0);
        let intensity = DVec3::splat(100.0);
        for dir in [
            DVec3::new(0.1, 0.1, -1.0).normalize(),
            DVec3::new(-0.4, 0.2, -1.0).normalize(),
            DVec3::new(0.0, 0.0, 1.0),
        ] {
            let length = 25.0;
            let geometry = RayGeometry::new(origin, dir, light);
            let direct = inscatter_quadrature(
                &m,
                intensity,
                light,
                origin,
                dir,
                length,
                |_| DVec3::ONE,
                &[],
                1e-12,
            );
            let semi = inscatter_segments(&m, intensity, geometry, &[(0.0, length)], |h, a| {
                g_reference(&m, h, a)
            });
            let rel = ((semi - direct) / direct).abs().max_element();
            assert!(rel < 1e-8, "{dir}: {semi} vs {direct}");
            // Two lit pieces with a shadowed gap.
            let vis = |p: DVec3| {
                DVec3::splat(f64::from(u8::from(
                    !(3.0..6.0).contains(&(p - origin).length()),
                )))
            };
            let direct = inscatter_quadrature(
                &m,
                intensity,
                light,
                origin,
                dir,
                length,
                vis,
                &[3.0, 6.0],
                1e-12,
            );
            let semi = inscatter_segments(
                &m,
                intensity,
                geometry,
                &[(0.0, 3.0), (6.0, length)],
                |h, a| g_reference(&m, h, a),
            );
            let rel = ((semi - direct) / direct).abs().max_element();
            assert!(rel < 1e-8, "{dir} shadowed: {semi} vs {direct}");
        }
    }
}
