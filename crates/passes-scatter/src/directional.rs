//! Directional light: the closed form of Hoffman and Preetham and its quadrature check.

use crate::phase::p_sigma;
use epigraph_scene::medium::Medium;
use glam::DVec3;

/// (exp(-beta a) - exp(-beta b)) / beta per channel, exact as beta -> 0 (then b - a).
pub fn attenuated_length(beta: DVec3, a: f64, b: f64) -> DVec3 {
    let one = |beta: f64| {
        if beta * (b - a) < 1e-8 {
            // Series of (1 - exp(-x)) / beta to second order keeps the small-beta limit exact.
            (-beta * a).exp() * (b - a) * (1.0 - 0.5 * beta * (b - a))
        } else {
            (-beta * a).exp() * -(-beta * (b - a)).exp_m1() / beta
        }
    };
    DVec3::new(one(beta.x), one(beta.y), one(beta.z))
}

/// Inscattered radiance of the lit segment [a, b] of a view ray (distances from the camera):
/// E P_sigma(cos) / beta_ext (exp(-beta_ext a) - exp(-beta_ext b)), with `cos` =
/// dot(view direction, direction to the light) and `irradiance` E per channel.
pub fn inscatter_segment(medium: &Medium, irradiance: DVec3, cos: f64, a: f64, b: f64) -> DVec3 {
    irradiance * p_sigma(medium, cos) * attenuated_length(medium.extinction(), a, b)
}

/// The same integral by adaptive quadrature of E V(s) exp(-beta_ext s) P_sigma(cos) over
/// [0, length], with visibility `v(s)` (1 = lit) and sorted interior jumps `breaks`.
pub fn inscatter_quadrature(
    medium: &Medium,
    irradiance: DVec3,
    cos: f64,
    length: f64,
    v: impl Fn(f64) -> DVec3,
    breaks: &[f64],
    tol: f64,
) -> DVec3 {
    let beta = medium.extinction();
    let phase = p_sigma(medium, cos);
    let mut pieces = vec![0.0];
    pieces.extend(breaks.iter().copied().filter(|&t| t > 0.0 && t < length));
    pieces.push(length);
    let integrand = |s: f64| irradiance * phase * v(s) * (-beta * s).exp();
    crate::quadrature::integrate_pieces(integrand, &pieces, tol)
}

/// Inscattering of a whole unshadowed ray of `length` (the segment [0, length]).
pub fn inscatter_unshadowed(medium: &Medium, irradiance: DVec3, cos: f64, length: f64) -> DVec3 {
    inscatter_segment(medium, irradiance, cos, 0.0, length)
}

/// Transmittance exp(-beta_ext s) of a path of length s.
pub fn transmittance(medium: &Medium, s: f64) -> DVec3 {
    (-medium.extinction() * s).exp()
}

#[cfg(test)]
mod tests {
    use super::*;
    use epigraph_scene::medium::Phase;

    fn medium(phase: Phase) -> Medium {
        Medium {
            rayleigh: DVec3::new(0.0058, 0.0135, 0.0331),
            mie: 0.02,
            mie_absorption: 0.002,
            mie_phase: phase,
        }
    }

    #[test]
    fn closed_form_matches_quadrature_to_1e_6() {
        let e = DVec3::new(8.0, 7.6, 6.8);
        let mut worst: f64 = 0.0;
        for phase in [
            Phase::Isotropic,
            Phase::HenyeyGreenstein(0.8),
            Phase::CornetteShanks(0.76),
        ] {
            let m = medium(phase);
            for cos in [-1.0, -0.4, 0.0, 0.7, 0.999] {
                for length in [0.01, 1.0, 17.5, 80.0, 500.0] {
                    let closed = inscatter_unshadowed(&m, e, cos, length);
                    let quad = inscatter_quadrature(&m, e, cos, length, |_| DVec3::ONE, &[], 1e-14);
                    let rel = ((closed - quad) / quad).abs().max_element();
                    worst = worst.max(rel);
                }
            }
        }
        assert!(worst < 1e-6, "worst relative error {worst:e}");
    }

    #[test]
    fn lit_segments_sum_to_the_shadowed_integral() {
        let m = medium(Phase::CornetteShanks(0.76));
        let e = DVec3::splat(5.0);
        // Lit on [0, 3) and [7, 12), shadowed on [3, 7) and beyond 12.
        let v = |s: f64| DVec3::splat(f64::from(u8::from(s < 3.0 || (7.0..12.0).contains(&s))));
        let quad = inscatter_quadrature(&m, e, 0.3, 20.0, v, &[3.0, 7.0, 12.0], 1e-14);
        let segments =
            inscatter_segment(&m, e, 0.3, 0.0, 3.0) + inscatter_segment(&m, e, 0.3, 7.0, 12.0);
        assert!(
            ((segments - quad) / quad).abs().max_element() < 1e-10,
            "{segments} {quad}"
        );
    }

    #[test]
    fn vanishing_extinction_tends_to_length_times_phase() {
        let m = Medium {
            rayleigh: DVec3::ZERO,
            mie: 1e-12,
            mie_absorption: 0.0,
            mie_phase: Phase::Isotropic,
        };
        let v = inscatter_unshadowed(&m, DVec3::ONE, 0.0, 10.0);
        let expected = 1e-12 / (4.0 * std::f64::consts::PI) * 10.0;
        assert!(
            ((v.x - expected) / expected).abs() < 1e-9,
            "{} {expected}",
            v.x
        );
    }
}
