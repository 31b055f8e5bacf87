//! Phase functions and the medium's P_sigma(cos) (docs/technique.md section 1). Each phase function
//! is normalised to 1 over the sphere; `cos` is dot(view direction, direction to the light).

use epigraph_scene::medium::{Medium, Phase};
use glam::DVec3;
use std::f64::consts::PI;

/// 1 / (4 pi).
pub fn isotropic() -> f64 {
    1.0 / (4.0 * PI)
}

/// Rayleigh: 3 / (16 pi) (1 + cos^2).
pub fn rayleigh(cos: f64) -> f64 {
    3.0 / (16.0 * PI) * (1.0 + cos * cos)
}

/// Henyey-Greenstein: (1 - g^2) / (4 pi (1 + g^2 - 2 g cos)^1.5).
pub fn henyey_greenstein(g: f64, cos: f64) -> f64 {
    (1.0 - g * g) / (4.0 * PI * (1.0 + g * g - 2.0 * g * cos).powf(1.5))
}

/// Cornette-Shanks: 3 (1 - g^2) / (8 pi (2 + g^2)) (1 + cos^2) / (1 + g^2 - 2 g cos)^1.5.
pub fn cornette_shanks(g: f64, cos: f64) -> f64 {
    3.0 * (1.0 - g * g) / (8.0 * PI * (2.0 + g * g)) * (1.0 + cos * cos)
        / (1.0 + g * g - 2.0 * g * cos).powf(1.5)
}

/// The Mie constituent's phase function.
pub fn mie(phase: &Phase, cos: f64) -> f64 {
    match *phase {
        Phase::Isotropic => isotropic(),
        Phase::HenyeyGreenstein(g) => henyey_greenstein(g, cos),
        Phase::CornetteShanks(g) => cornette_shanks(g, cos),
    }
}

/// P_sigma(cos) = beta_R p_R(cos) + beta_M p_M(cos), per channel.
pub fn p_sigma(medium: &Medium, cos: f64) -> DVec3 {
    medium.rayleigh * rayleigh(cos) + DVec3::splat(medium.mie * mie(&medium.mie_phase, cos))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::quadrature::integrate;

    /// Integral over the sphere of a function of cos: 2 pi times the integral over [-1, 1].
    fn over_sphere(p: impl Fn(f64) -> f64) -> f64 {
        2.0 * PI * integrate(|c| DVec3::splat(p(c)), -1.0, 1.0, 1e-12).x
    }

    #[test]
    fn every_phase_function_integrates_to_one() {
        assert!((over_sphere(|_| isotropic()) - 1.0).abs() < 1e-4);
        assert!((over_sphere(rayleigh) - 1.0).abs() < 1e-4);
        for g in [-0.9, -0.3, 0.0, 0.5, 0.76, 0.98] {
            let hg = over_sphere(|c| henyey_greenstein(g, c));
            let cs = over_sphere(|c| cornette_shanks(g, c));
            assert!((hg - 1.0).abs() < 1e-4, "HG g={g}: {hg}");
            assert!((cs - 1.0).abs() < 1e-4, "CS g={g}: {cs}");
        }
    }

    #[test]
    fn forward_scattering_peaks_towards_the_light() {
        assert!(henyey_greenstein(0.76, 1.0) > 100.0 * henyey_greenstein(0.76, -1.0));
        // Cornette-Shanks at g = 0 is Rayleigh's shape.
        assert!((cornette_shanks(0.0, 0.3) - rayleigh(0.3)).abs() < 1e-15);
    }

    #[test]
    fn p_sigma_integrates_to_the_scattering_coefficient() {
        let medium = Medium {
            rayleigh: DVec3::new(0.01, 0.02, 0.04),
            mie: 0.03,
            mie_absorption: 0.01,
            mie_phase: Phase::CornetteShanks(0.76),
        };
        let total = 2.0 * PI * integrate(|c| p_sigma(&medium, c), -1.0, 1.0, 1e-12);
        let expected = DVec3::new(0.04, 0.05, 0.07);
        assert!((total - expected).abs().max_element() < 1e-8, "{total}");
    }
}
