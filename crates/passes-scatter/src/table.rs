//! The point-light table G(h, a) (docs/technique.md section 1) built on the CPU in f64 with exactly
//! the algorithm of `shaders/point_light_table.wgsl`, and sampled like the GPU samples it.
//!
//! Layout: `size` x `size` texels; column j holds a_j = -D + (j + 1/2) 2D / size (texture u),
//! row i holds h_i = (i + 1/2) D / size (texture v). Each row integrates
//! F(h, theta) = integral_theta^{pi/2} exp(-beta h (tan + sec)) P_sigma(-sin) dtheta over
//! `CELLS` cells, equal in psi where sin(theta) is a 7th-degree smooth step of psi (finer
//! towards +-pi/2; 3-point Gauss-Legendre each), sums them from
//! the far end (every texel of a row shares those sums) and adds the partial cell from
//! theta_a = atan(a / h) in `PARTIAL_STEPS` sub-cells; then G = exp(beta a + ln F) / h.

use crate::phase::p_sigma;
use epigraph_scene::medium::Medium;
use glam::DVec3;

/// Table width and height in texels (the GDC sample's 512).
pub const TABLE_SIZE: usize = 512;

/// Theta cells per row.
pub const CELLS: usize = 512;

/// Sub-cells of the partial cell from theta_a: where a >> h the whole integral lies in a
/// sliver next to pi/2 that decays like exp(-2 beta x), too steep for one 3-point rule.
pub const PARTIAL_STEPS: usize = 8;

/// 3-point Gauss-Legendre nodes and weights on [-1, 1].
const GAUSS3: [(f64, f64); 3] = [
    (-0.774_596_669_241_483_4, 5.0 / 9.0),
    (0.0, 8.0 / 9.0),
    (0.774_596_669_241_483_4, 5.0 / 9.0),
];

/// A built table: RGB G values, row-major (row = h index, column = a index).
#[derive(Debug, Clone, PartialEq)]
pub struct PointLightTable {
    /// Texels per side.
    pub size: usize,
    /// Range D: h in [0, D], a in [-D, D].
    pub range: f64,
    /// G(h_i, a_j) at `i * size + j`.
    pub texels: Vec<DVec3>,
}

/// Q(psi) = 16 + 29 psi + 20 psi^2 + 5 psi^3: 1 - sin(theta) = (1 - psi)^4 Q(psi) / 16 and
/// 1 + sin(theta) = (1 + psi)^4 Q(-psi) / 16 for the map below, so neither cancels.
fn q(psi: f64) -> f64 {
    16.0 + psi * (29.0 + psi * (20.0 + psi * 5.0))
}

/// The row integrand exp(-beta h (tan theta + sec theta)) P_sigma(-sin theta) dtheta/dpsi at
/// psi, where sin(theta) = (35 psi - 35 psi^3 + 21 psi^5 - 5 psi^7) / 16 (the 7th-degree
/// smooth step): cells uniform in psi shrink as (1 -+ psi)^4 towards theta = +-pi/2, where
/// x = h tan(theta) runs off to infinity, and everything is algebraic (Vulkan only requires
/// sin and cos to 2^-11 absolute, too coarse for this table):
/// tan + sec = ((1 + psi) / (1 - psi))^2 sqrt(Q(-psi) / Q(psi)),
/// dtheta/dpsi = 35 (1 - psi^2) / sqrt(Q(psi) Q(-psi)).
fn row_integrand(medium: &Medium, beta: DVec3, h: f64, psi: f64) -> DVec3 {
    let (qp, qm) = (q(psi), q(-psi));
    let ratio = (1.0 + psi) / (1.0 - psi);
    let k = h * ratio * ratio * (qm / qp).sqrt();
    let p2 = psi * psi;
    let sin_theta = psi * (35.0 + p2 * (-35.0 + p2 * (21.0 - 5.0 * p2))) / 16.0;
    let jacobian = 35.0 * (1.0 - p2) / (qp * qm).sqrt();
    let attenuation = DVec3::new(decay(beta.x * k), decay(beta.y * k), decay(beta.z * k));
    attenuation * p_sigma(medium, -sin_theta) * jacobian
}

/// exp(-x) with exp(-0 * inf) = 1 (no extinction means no decay even at theta = pi/2).
fn decay(x: f64) -> f64 {
    if x.is_nan() {
        1.0
    } else {
        (-x).exp()
    }
}

/// Bisection steps of `psi_of` (the GPU runs the same count).
pub const PSI_BISECTIONS: u32 = 40;

/// psi with sin(theta(psi)) = a / sqrt(a^2 + h^2), by bisection on w = 1 - |psi| of
/// w^4 Q(1 - w) / 16 = 1 - |sin| = h^2 / (r (r + |a|)), increasing in w.
fn psi_of(h: f64, a: f64) -> f64 {
    let r = (a * a + h * h).sqrt();
    let target = h * h / (r * (r + a.abs()));
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for _ in 0..PSI_BISECTIONS {
        let w = 0.5 * (lo + hi);
        let w2 = w * w;
        if w2 * w2 * q(1.0 - w) / 16.0 < target {
            lo = w;
        } else {
            hi = w;
        }
    }
    let magnitude = 1.0 - 0.5 * (lo + hi);
    if a >= 0.0 {
        magnitude
    } else {
        -magnitude
    }
}

/// 3-point Gauss-Legendre integral over psi in [p0, p1] of [`row_integrand`].
fn cell(medium: &Medium, beta: DVec3, h: f64, p0: f64, p1: f64) -> DVec3 {
    let mid = 0.5 * (p0 + p1);
    let half = 0.5 * (p1 - p0);
    GAUSS3
        .iter()
        .map(|&(x, w)| row_integrand(medium, beta, h, mid + half * x) * w)
        .sum::<DVec3>()
        * half
}

impl PointLightTable {
    /// h of row i.
    pub fn row_h(&self, i: usize) -> f64 {
        (i as f64 + 0.5) * self.range / self.size as f64
    }

    /// a of column j.
    pub fn column_a(&self, j: usize) -> f64 {
        -self.range + (j as f64 + 0.5) * 2.0 * self.range / self.size as f64
    }

    /// G at texel (row i, column j).
    pub fn texel(&self, i: usize, j: usize) -> DVec3 {
        self.texels[i * self.size + j]
    }

    /// Builds the table for `medium` over range `range` with `size` texels per side.
    pub fn build(medium: &Medium, range: f64, size: usize) -> Self {
        let mut table = PointLightTable {
            size,
            range,
            texels: Vec::with_capacity(size * size),
        };
        let beta = medium.extinction();
        let dp = 2.0 / CELLS as f64;
        let psi = |k: usize| -1.0 + k as f64 * dp;
        for i in 0..size {
            let h = table.row_h(i);
            // suffix[k] = integral from theta_k to pi/2.
            let mut suffix = vec![DVec3::ZERO; CELLS + 1];
            for k in (0..CELLS).rev() {
                suffix[k] = suffix[k + 1] + cell(medium, beta, h, psi(k), psi(k + 1));
            }
            for j in 0..size {
                let a = table.column_a(j);
                let psi_a = psi_of(h, a);
                let k = (((psi_a + 1.0) / dp) as usize).min(CELLS - 1);
                let step = (psi(k + 1) - psi_a) / PARTIAL_STEPS as f64;
                let partial: DVec3 = (0..PARTIAL_STEPS)
                    .map(|m| {
                        let p0 = psi_a + m as f64 * step;
                        cell(medium, beta, h, p0, p0 + step)
                    })
                    .sum();
                let f = suffix[k + 1] + partial;
                table.texels.push(g_from_f(beta, a, h, f));
            }
        }
        table
    }

    /// Bilinear look-up at texel centres with clamp to edge, as the GPU's `linear_clamp`.
    pub fn sample(&self, h: f64, a: f64) -> DVec3 {
        let n = self.size as f64;
        let x = ((a + self.range) / (2.0 * self.range) * n - 0.5).clamp(0.0, n - 1.0);
        let y = (h / self.range * n - 0.5).clamp(0.0, n - 1.0);
        let (x0, y0) = (x.floor() as usize, y.floor() as usize);
        let (x1, y1) = ((x0 + 1).min(self.size - 1), (y0 + 1).min(self.size - 1));
        let (fx, fy) = (x - x0 as f64, y - y0 as f64);
        let row = |i| self.texel(i, x0) * (1.0 - fx) + self.texel(i, x1) * fx;
        row(y0) * (1.0 - fy) + row(y1) * fy
    }
}

/// G = exp(beta a) F / h, computed as exp(beta a + ln F) so neither factor overflows alone.
fn g_from_f(beta: DVec3, a: f64, h: f64, f: DVec3) -> DVec3 {
    let one = |b: f64, f: f64| {
        if f > 0.0 {
            (b * a + f.ln()).exp() / h
        } else {
            0.0
        }
    };
    DVec3::new(one(beta.x, f.x), one(beta.y, f.y), one(beta.z, f.z))
}

/// Largest relative error of the table against [`crate::point::g_reference`] over every
/// `stride`-th row and column (plus the last ones), counting texels whose reference value is
/// above `floor` times the table's maximum; returns (error, row, column).
pub fn max_relative_error(
    table: &PointLightTable,
    medium: &Medium,
    stride: usize,
    floor: f64,
) -> (f64, usize, usize) {
    let max = table
        .texels
        .iter()
        .map(|t| t.max_element())
        .fold(0.0, f64::max);
    let pick = |n: usize| (0..n).step_by(stride).chain([n - 1]);
    let mut worst = (0.0, 0, 0);
    for i in pick(table.size) {
        for j in pick(table.size) {
            let reference = crate::point::g_reference(medium, table.row_h(i), table.column_a(j));
            let got = table.texel(i, j);
            for c in 0..3 {
                if reference[c] > floor * max {
                    let rel = ((got[c] - reference[c]) / reference[c]).abs();
                    if rel > worst.0 {
                        worst = (rel, i, j);
                    }
                }
            }
        }
    }
    worst
}

#[cfg(test)]
mod tests {
    use super::*;
    use epigraph_scene::medium::Phase;

    fn medium(phase: Phase) -> Medium {
        Medium {
            rayleigh: DVec3::new(0.01, 0.02, 0.04),
            mie: 0.03,
            mie_absorption: 0.0,
            mie_phase: phase,
        }
    }

    #[test]
    fn table_matches_quadrature_within_1e_3() {
        for phase in [
            Phase::CornetteShanks(0.76),
            Phase::HenyeyGreenstein(0.8),
            Phase::Isotropic,
        ] {
            let m = medium(phase);
            let table = PointLightTable::build(&m, 60.0, TABLE_SIZE);
            let (err, i, j) = max_relative_error(&table, &m, 37, 1e-6);
            assert!(
                err < 1e-3,
                "{phase:?}: relative error {err:e} at row {i}, column {j}"
            );
        }
    }

    #[test]
    fn sampling_at_texel_centres_returns_texels() {
        let m = medium(Phase::CornetteShanks(0.6));
        let table = PointLightTable::build(&m, 20.0, 32);
        let (i, j) = (5, 17);
        let v = table.sample(table.row_h(i), table.column_a(j));
        assert!((v - table.texel(i, j)).abs().max_element() < 1e-12 * v.max_element());
        // Half-way between two columns is their mean.
        let mid = table.sample(
            table.row_h(i),
            0.5 * (table.column_a(j) + table.column_a(j + 1)),
        );
        let mean = 0.5 * (table.texel(i, j) + table.texel(i, j + 1));
        assert!((mid - mean).abs().max_element() < 1e-12 * mean.max_element());
    }
}
