//! A fine f64 table of the optical depth towards the sun over (height, cosine), for the second order's many sun rays; built once per atmosphere.

use super::grading::Present;
use super::optical::{depth, optical_lengths, SUN_SCHEME};
use super::ray::{hits_ground, shell_span};
use crate::planet::{Atmosphere, Profile};
use glam::DVec3;
use std::sync::{Arc, Mutex};

/// Rows of the table of upward rays, about evenly in sqrt(height).
const HEIGHTS: usize = 160;
/// Columns, at upward cosines (j / (COSINES - 1))^2.
const COSINES: usize = 96;
/// Rows of the table of horizontal rays.
const HORIZONTAL: usize = 512;

/// Weights of the 4-point Lagrange interpolant at `s` (in node units from the first node).
#[inline]
fn lagrange4(s: f64) -> [f64; 4] {
    let (s1, s2, s3) = (s - 1.0, s - 2.0, s - 3.0);
    [
        s1 * s2 * s3 * (-1.0 / 6.0),
        s * s2 * s3 * 0.5,
        s * s1 * s3 * -0.5,
        s * s1 * s2 * (1.0 / 6.0),
    ]
}

/// Rows at heights even in sqrt(height) between the ground, each kink of a tent and the
/// top, with a row on every kink; a cubic stencil never straddles a kink, where the depth's
/// second derivative jumps.
struct Rows {
    /// sqrt(height / thickness) at the pieces' ends, ascending from 0 to 1.
    ends: Vec<f64>,
    /// The row at each end.
    rows: Vec<usize>,
    thickness: f64,
}

impl Rows {
    fn new(atm: &Atmosphere, total: usize) -> Rows {
        let thickness = atm.thickness();
        let mut ends = vec![0.0, 1.0];
        for p in Present::of(atm).profiles() {
            if let Profile::Tent { bottom, peak, top } = *p {
                for k in [bottom, peak, top] {
                    if k > 0.0 && k < thickness {
                        ends.push((k / thickness).sqrt());
                    }
                }
            }
        }
        ends.sort_by(f64::total_cmp);
        ends.dedup();
        // Rows in proportion to each piece's share of sqrt(height), at least 4 a piece.
        let mut rows = vec![0];
        for pair in ends.windows(2) {
            let share = ((pair[1] - pair[0]) * (total - 1) as f64).round() as usize;
            rows.push(rows.last().unwrap() + share.max(3));
        }
        Rows {
            ends,
            rows,
            thickness,
        }
    }

    /// The number of rows.
    fn len(&self) -> usize {
        self.rows.last().unwrap() + 1
    }

    /// The height of row `i`.
    fn height(&self, i: usize) -> f64 {
        let k = self.rows.windows(2).position(|w| i <= w[1]).unwrap_or(0);
        let f = (i - self.rows[k]) as f64 / (self.rows[k + 1] - self.rows[k]) as f64;
        let y = self.ends[k] + f * (self.ends[k + 1] - self.ends[k]);
        self.thickness * y * y
    }

    /// The first row of the stencil at height `h`, inside h's piece, and its weights.
    #[inline]
    fn stencil(&self, h: f64) -> (usize, [f64; 4]) {
        let y = (h / self.thickness).clamp(0.0, 1.0).sqrt();
        let mut k = 0;
        while k + 2 < self.ends.len() && y >= self.ends[k + 1] {
            k += 1;
        }
        let (r0, r1) = (self.rows[k], self.rows[k + 1]);
        let u =
            r0 as f64 + (y - self.ends[k]) / (self.ends[k + 1] - self.ends[k]) * (r1 - r0) as f64;
        let first = (u as usize).saturating_sub(1).clamp(r0, r1 - 3);
        (first, lagrange4(u - first as f64))
    }
}

/// The optical depth to the top along upward rays (cosine 0 to 1) from every height, and
/// along the horizontal; downward rays are the difference of the two.
pub(super) struct SunTable {
    atm: Atmosphere,
    rows: Rows,
    tau: Vec<DVec3>,
    /// The optical depth along the horizontal from each height, on finer rows: a ray grazing
    /// a tent's kink gives it a (kink - height)^1.5 term, which a cubic interpolant misses
    /// by (row spacing)^1.5.
    horizontal_rows: Rows,
    horizontal: Vec<DVec3>,
}

impl SunTable {
    fn build(atm: &Atmosphere) -> SunTable {
        let mut scratch = Vec::new();
        let mut up = |h: f64, mu: f64| {
            let r = (atm.ground_radius + h).min(atm.top_radius);
            match shell_span(atm.ground_radius, atm.top_radius, r, mu, f64::INFINITY) {
                Some(span) => depth(
                    atm,
                    optical_lengths(atm, &SUN_SCHEME, r, mu, &span, &mut scratch),
                ),
                None => DVec3::ZERO,
            }
        };
        let rows = Rows::new(atm, HEIGHTS);
        let mut tau = Vec::with_capacity(rows.len() * COSINES);
        for i in 0..rows.len() {
            for j in 0..COSINES {
                let x = j as f64 / (COSINES - 1) as f64;
                tau.push(up(rows.height(i), x * x));
            }
        }
        let horizontal_rows = Rows::new(atm, HORIZONTAL);
        let horizontal = (0..horizontal_rows.len())
            .map(|i| up(horizontal_rows.height(i), 0.0))
            .collect();
        SunTable {
            atm: *atm,
            rows,
            tau,
            horizontal_rows,
            horizontal,
        }
    }

    /// The optical depth upwards from height `h` along cosine `mu` >= 0, interpolated.
    #[inline]
    fn upward(&self, h: f64, mu: f64) -> DVec3 {
        let v = mu.clamp(0.0, 1.0).sqrt() * (COSINES - 1) as f64;
        let (i0, wu) = self.rows.stencil(h);
        let j0 = (v as usize).saturating_sub(1).min(COSINES - 4);
        let wv = lagrange4(v - j0 as f64);
        let block = &self.tau[i0 * COSINES + j0..][..3 * COSINES + 4];
        let mut sum = DVec3::ZERO;
        for (di, wi) in wu.iter().enumerate() {
            let row = &block[di * COSINES..di * COSINES + 4];
            sum += (row[0] * wv[0] + row[1] * wv[1] + row[2] * wv[2] + row[3] * wv[3]) * *wi;
        }
        sum
    }

    /// The optical depth along the horizontal from height `h`, interpolated.
    #[inline]
    fn horizontal(&self, h: f64) -> DVec3 {
        let (i0, w) = self.horizontal_rows.stencil(h);
        let at = &self.horizontal[i0..i0 + 4];
        at[0] * w[0] + at[1] * w[1] + at[2] * w[2] + at[3] * w[3]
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

    /// The largest difference of any channel between the table's transmittance and the direct
    /// quadrature's, over heights and cosines, the horizon included.
    fn worst_error(atm: &Atmosphere) -> f64 {
        let table = sun_table(atm);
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
                    let direct = sun_transmittance(atm, position, sun);
                    let cached = table.transmittance(r, mu);
                    worst = worst.max((direct - cached).abs().max_element());
                }
            }
        }
        worst
    }

    /// Within 2e-5 everywhere, rays grazing the ozone tent's kinks (integrated directly)
    /// included.
    #[test]
    fn table_matches_the_direct_quadrature() {
        let no_ozone = Atmosphere {
            ozone: DVec3::ZERO,
            ..Atmosphere::earth()
        };
        for atm in [Atmosphere::earth(), no_ozone, Atmosphere::synthetic()] {
            let worst = worst_error(&atm);
            println!("table off the quadrature by {worst:.2e}");
            assert!(worst < 2e-5, "table off the quadrature by {worst}");
        }
    }
}
