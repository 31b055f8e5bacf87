//! A fine f64 table of the optical depth towards the sun over (height, cosine), for the second order's many sun rays; built once per atmosphere.

use super::optical::{depth, optical_lengths, SUN_SCHEME};
use super::ray::{hits_ground, shell_span};
use crate::planet::Atmosphere;
use glam::DVec3;
use std::sync::{Arc, Mutex};

/// Rows, at heights thickness (i / (HEIGHTS - 1))^2.
const HEIGHTS: usize = 160;
/// Columns, at upward cosines (j / (COSINES - 1))^2.
const COSINES: usize = 96;

/// The optical depth to the top along upward rays (cosine 0 to 1) from every height; downward
/// rays are the difference of two upward ones.
pub(super) struct SunTable {
    atm: Atmosphere,
    tau: Vec<DVec3>,
}

/// Weights of the 4-point Lagrange interpolant at `u` (in node units, >= 0) and its first
/// node, kept inside 0..n.
#[inline]
fn stencil(u: f64, n: usize) -> (usize, [f64; 4]) {
    let first = (u as usize).saturating_sub(1).min(n - 4);
    let s = u - first as f64;
    let (s1, s2, s3) = (s - 1.0, s - 2.0, s - 3.0);
    (
        first,
        [
            -s1 * s2 * s3 / 6.0,
            s * s2 * s3 / 2.0,
            -s * s1 * s3 / 2.0,
            s * s1 * s2 / 6.0,
        ],
    )
}

impl SunTable {
    fn build(atm: &Atmosphere) -> SunTable {
        let mut tau = Vec::with_capacity(HEIGHTS * COSINES);
        let mut scratch = Vec::new();
        for i in 0..HEIGHTS {
            let y = i as f64 / (HEIGHTS - 1) as f64;
            let r = (atm.ground_radius + atm.thickness() * y * y).min(atm.top_radius);
            for j in 0..COSINES {
                let x = j as f64 / (COSINES - 1) as f64;
                let mu = x * x;
                tau.push(
                    match shell_span(atm.ground_radius, atm.top_radius, r, mu, f64::INFINITY) {
                        Some(span) => depth(
                            atm,
                            optical_lengths(atm, &SUN_SCHEME, r, mu, &span, &mut scratch),
                        ),
                        None => DVec3::ZERO,
                    },
                );
            }
        }
        SunTable { atm: *atm, tau }
    }

    /// The node coordinate of height `h` down the table's rows.
    #[inline]
    fn row(&self, h: f64) -> f64 {
        (h / self.atm.thickness()).clamp(0.0, 1.0).sqrt() * (HEIGHTS - 1) as f64
    }

    /// The optical depth upwards from height `h` along cosine `mu` >= 0, interpolated.
    #[inline]
    fn upward(&self, h: f64, mu: f64) -> DVec3 {
        let v = mu.clamp(0.0, 1.0).sqrt() * (COSINES - 1) as f64;
        let (i0, wu) = stencil(self.row(h), HEIGHTS);
        let (j0, wv) = stencil(v, COSINES);
        let mut sum = DVec3::ZERO;
        for (di, wi) in wu.iter().enumerate() {
            let start = (i0 + di) * COSINES + j0;
            let row: &[DVec3; 4] = self.tau[start..start + 4].try_into().unwrap();
            sum += (row[0] * wv[0] + row[1] * wv[1] + row[2] * wv[2] + row[3] * wv[3]) * *wi;
        }
        sum
    }

    /// The optical depth along the horizontal from height `h`: the first column, interpolated.
    #[inline]
    fn horizontal(&self, h: f64) -> DVec3 {
        let (i0, wu) = stencil(self.row(h), HEIGHTS);
        let at = |di: usize| self.tau[(i0 + di) * COSINES];
        at(0) * wu[0] + at(1) * wu[1] + at(2) * wu[2] + at(3) * wu[3]
    }

    /// The optical depth towards the sun from radius `r` with the sun's cosine `mu_s`, `None`
    /// where the ray meets the ground. A downward ray's depth is twice the horizontal one from
    /// its tangent point less the upward one from its mirror image.
    #[inline]
    pub fn depth(&self, r: f64, mu_s: f64) -> Option<DVec3> {
        let g = self.atm.ground_radius;
        if hits_ground(r, mu_s, g) {
            return None;
        }
        let h = r - g;
        let tau = if mu_s >= 0.0 {
            self.upward(h, mu_s)
        } else {
            let tangent = r * ((1.0 - mu_s) * (1.0 + mu_s)).sqrt() - g;
            self.horizontal(tangent.max(0.0)) * 2.0 - self.upward(h, -mu_s)
        };
        Some(tau.max(DVec3::ZERO))
    }

    /// The transmittance towards the sun: e^(-depth), zero where the ray meets the ground.
    #[cfg(test)]
    pub fn transmittance(&self, r: f64, mu_s: f64) -> DVec3 {
        self.depth(r, mu_s).map_or(DVec3::ZERO, |d| (-d).exp())
    }
}

/// The table of `atm`, built on first use; the last few atmospheres' tables are kept.
pub(super) fn sun_table(atm: &Atmosphere) -> Arc<SunTable> {
    static TABLES: Mutex<Vec<Arc<SunTable>>> = Mutex::new(Vec::new());
    let find = |tables: &Vec<Arc<SunTable>>| tables.iter().find(|t| t.atm == *atm).cloned();
    if let Some(t) = find(&TABLES.lock().unwrap_or_else(|e| e.into_inner())) {
        return t;
    }
    let built = Arc::new(SunTable::build(atm));
    let mut tables = TABLES.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(t) = find(&tables) {
        return t;
    }
    tables.push(built.clone());
    if tables.len() > 4 {
        tables.remove(0);
    }
    built
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::sun_transmittance;

    /// The table against the direct quadrature over heights and cosines, horizon included.
    #[test]
    fn table_matches_the_direct_quadrature() {
        for atm in [Atmosphere::earth(), Atmosphere::synthetic()] {
            let table = sun_table(&atm);
            let mut worst = 0.0f64;
            for i in 0..37 {
                let h = atm.thickness() * (i as f64 / 36.0).powi(2) * 0.999 + 1.3;
                let r = atm.ground_radius + h;
                let horizon = -(((r - atm.ground_radius) * (r + atm.ground_radius)).sqrt() / r);
                for j in 0..101 {
                    let mu = -1.0 + 2.0 * (j as f64 + 0.37) / 101.0;
                    for mu in [mu, horizon + 1e-4 * (j as f64 + 1.0), horizon - 1e-6] {
                        let position = DVec3::new(0.0, r, 0.0);
                        let sun = DVec3::new((1.0 - mu * mu).max(0.0).sqrt(), mu, 0.0);
                        let direct = sun_transmittance(&atm, position, sun);
                        let cached = table.transmittance(r, mu);
                        worst = worst.max((direct - cached).abs().max_element());
                    }
                }
            }
            assert!(worst < 2e-5, "table off the quadrature by {worst}");
        }
    }
}
