//! The validated medium: Rayleigh plus Mie, homogeneous. The phase math lives in
//! `epigraph-passes-scatter`; this is the data it evaluates.

use glam::DVec3;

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
}
