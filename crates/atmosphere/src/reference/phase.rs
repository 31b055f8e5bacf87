//! The phase functions: Rayleigh's and Cornette-Shanks' for Mie, of the cosine c between the view direction and the direction towards the light.

use std::f64::consts::PI;

/// Rayleigh: 3 / (16 pi) (1 + c^2).
#[inline]
pub(super) fn rayleigh(c: f64) -> f64 {
    3.0 / (16.0 * PI) * (1.0 + c * c)
}

/// Cornette-Shanks with asymmetry g: 3 (1 - g^2)(1 + c^2) / (8 pi (2 + g^2)(1 + g^2 - 2 g c)^1.5).
#[inline]
pub(super) fn mie(c: f64, g: f64) -> f64 {
    let k = 1.0 + g * g - 2.0 * g * c;
    3.0 * (1.0 - g * g) * (1.0 + c * c) / (8.0 * PI * (2.0 + g * g) * k * k.sqrt())
}

/// The angle (radians) within which Mie's forward peak for asymmetry g holds most of its
/// height, used to grade rules over directions towards it: about 1 - |g|.
#[inline]
pub(super) fn mie_peak_width(g: f64) -> f64 {
    (1.0 - g.abs()).clamp(0.02, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Integrates over the sphere of directions, as a function of c only.
    fn sphere_integral(f: impl Fn(f64) -> f64) -> f64 {
        let n = 200_000;
        (0..n)
            .map(|i| {
                let c = -1.0 + 2.0 * (i as f64 + 0.5) / n as f64;
                2.0 * PI * f(c) * 2.0 / n as f64
            })
            .sum()
    }

    #[test]
    fn phase_functions_are_normalised() {
        assert!((sphere_integral(rayleigh) - 1.0).abs() < 1e-9);
        for g in [0.0, 0.5, 0.8] {
            let total = sphere_integral(|c| mie(c, g));
            assert!((total - 1.0).abs() < 1e-6, "g {g}: {total}");
        }
    }
}
