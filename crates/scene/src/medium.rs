//! The validated medium: Rayleigh plus Mie, homogeneous. The renderer's phase math lives in
//! `epigraph-passes-scatter`; here are the data it evaluates and the phase functions' peaks
//! and angle integrals, which bound the radiance a scene can form.

use glam::DVec3;
use std::f64::consts::PI;

/// Phase function of the Mie constituent.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Phase {
    /// 1 / (4 pi).
    Isotropic,
    /// Henyey-Greenstein with asymmetry g in (-1, 1).
    HenyeyGreenstein(f64),
    /// Cornette-Shanks with asymmetry g in (-1, 1).
    CornetteShanks(f64),
}

impl Phase {
    /// Stable numeric code shared with WGSL: 0 isotropic, 1 Henyey-Greenstein, 2 Cornette-Shanks.
    pub fn code(&self) -> u32 {
        match self {
            Phase::Isotropic => 0,
            Phase::HenyeyGreenstein(_) => 1,
            Phase::CornetteShanks(_) => 2,
        }
    }

    /// Asymmetry parameter (0 for isotropic).
    pub fn g(&self) -> f64 {
        match *self {
            Phase::Isotropic => 0.0,
            Phase::HenyeyGreenstein(g) | Phase::CornetteShanks(g) => g,
        }
    }
}

/// Simpson intervals over the scattering angle: 13 across the forward peak at |g| = 0.99.
const ANGLE_STEPS: usize = 4096;

impl Phase {
    /// Value at `cos` = dot(view direction, direction to the light); each integrates to 1 over
    /// the sphere.
    pub fn eval(&self, cos: f64) -> f64 {
        let g = self.g();
        let d = 1.0 + g * g - 2.0 * g * cos;
        match self {
            Phase::Isotropic => 1.0 / (4.0 * PI),
            Phase::HenyeyGreenstein(_) => (1.0 - g * g) / (4.0 * PI * d * d.sqrt()),
            Phase::CornetteShanks(_) => {
                3.0 * (1.0 - g * g) * (1.0 + cos * cos) / (8.0 * PI * (2.0 + g * g) * d * d.sqrt())
            }
        }
    }

    /// Integral over the scattering angle theta in [0, pi] (not over the sphere), by Simpson's
    /// rule: the unshadowed inscattering of a ray passing a unit point light at distance h is
    /// at most this over h.
    pub fn angle_integral(&self) -> f64 {
        let step = PI / ANGLE_STEPS as f64;
        let sum: f64 = (0..=ANGLE_STEPS)
            .map(|i| {
                let weight = match i {
                    0 | ANGLE_STEPS => 1.0,
                    _ if i % 2 == 1 => 4.0,
                    _ => 2.0,
                };
                weight * self.eval((i as f64 * step).cos())
            })
            .sum();
        sum * step / 3.0
    }

    /// Largest value over all angles (forward or backward, where |g| peaks).
    pub fn max(&self) -> f64 {
        let a = self.g().abs();
        match self {
            Phase::Isotropic => 1.0 / (4.0 * PI),
            Phase::HenyeyGreenstein(_) => (1.0 + a) / (4.0 * PI * (1.0 - a).powi(2)),
            Phase::CornetteShanks(g) => {
                3.0 * (1.0 + a) / (4.0 * PI * (2.0 + g * g) * (1.0 - a).powi(2))
            }
        }
    }
}

/// Homogeneous single-scattering medium, coefficients per metre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Medium {
    /// Rayleigh scattering coefficient, RGB.
    pub rayleigh: DVec3,
    /// Mie scattering coefficient (grey).
    pub mie: f64,
    /// Mie absorption, counted in extinction only.
    pub mie_absorption: f64,
    /// Mie phase function.
    pub mie_phase: Phase,
}

impl Default for Medium {
    /// Clear air: nothing scatters or absorbs.
    fn default() -> Medium {
        Medium {
            rayleigh: DVec3::ZERO,
            mie: 0.0,
            mie_absorption: 0.0,
            mie_phase: Phase::Isotropic,
        }
    }
}

impl Medium {
    /// beta_ext = beta_R + beta_M + Mie absorption, per channel.
    pub fn extinction(&self) -> DVec3 {
        self.rayleigh + DVec3::splat(self.mie + self.mie_absorption)
    }

    /// Largest beta_R p_R + beta_M p_M over all angles, per channel (both peak along the light).
    pub fn max_phase_scattering(&self) -> DVec3 {
        self.rayleigh * (3.0 / (8.0 * PI)) + DVec3::splat(self.mie * self.mie_phase.max())
    }

    /// Integral of beta_R p_R + beta_M p_M over the scattering angle in [0, pi], per channel
    /// (Rayleigh's is 3 / (16 pi) (pi + pi / 2) = 9 / 32).
    pub fn angle_integral_scattering(&self) -> DVec3 {
        self.rayleigh * (9.0 / 32.0) + DVec3::splat(self.mie * self.mie_phase.angle_integral())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phase_peaks_match_their_formulas_at_the_peak_angle() {
        // Henyey-Greenstein at cos = 1: (1 - g^2) / (4 pi (1 - g)^3); g = 0.5 gives 6 / (4 pi).
        let hg = Phase::HenyeyGreenstein(-0.5).max();
        assert!((hg - 6.0 / (4.0 * PI)).abs() < 1e-12, "{hg}");
        // Cornette-Shanks at cos = 1: 3 (1 - g^2) 2 / (8 pi (2 + g^2) (1 - g)^3).
        let cs = Phase::CornetteShanks(0.5).max();
        let expected = 3.0 * 0.75 * 2.0 / (8.0 * PI * 2.25 * 0.125);
        assert!((cs - expected).abs() < 1e-12, "{cs} vs {expected}");
        assert_eq!(Phase::CornetteShanks(0.0).max(), 3.0 / (8.0 * PI));
        let hg = Phase::HenyeyGreenstein(0.76);
        assert!((hg.eval(1.0) / hg.max() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn angle_integrals_match_closed_forms() {
        // Isotropic: pi / (4 pi); Henyey-Greenstein: E(4g / (1 + g)^2) / (2 pi (1 - g)) with
        // E the complete elliptic integral of the second kind (0.35451 at g = 0.5, 15.9167 at
        // 0.99, by a million-point quadrature of E).
        assert!((Phase::Isotropic.angle_integral() - 0.25).abs() < 1e-12);
        for (g, expected) in [(0.5, 0.354_514_8), (0.99, 15.916_736), (-0.99, 15.916_736)] {
            let got = Phase::HenyeyGreenstein(g).angle_integral();
            assert!((got / expected - 1.0).abs() < 1e-4, "g {g}: {got}");
        }
        let cs = Phase::CornetteShanks(0.0).angle_integral();
        assert!((cs - 9.0 / 32.0).abs() < 1e-9, "{cs}");
    }
}
