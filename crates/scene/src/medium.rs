//! The validated medium: Rayleigh plus Mie, homogeneous. The phase math lives in
//! `epigraph-passes-scatter`; this is the data it evaluates.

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

impl Phase {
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

impl Medium {
    /// beta_ext = beta_R + beta_M + Mie absorption, per channel.
    pub fn extinction(&self) -> DVec3 {
        self.rayleigh + DVec3::splat(self.mie + self.mie_absorption)
    }

    /// Largest beta_R p_R + beta_M p_M over all angles, per channel (both peak along the light).
    pub fn max_phase_scattering(&self) -> DVec3 {
        self.rayleigh * (3.0 / (8.0 * PI)) + DVec3::splat(self.mie * self.mie_phase.max())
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
    }
}
