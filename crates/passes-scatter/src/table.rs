//! The point-light table (docs/technique.md section 1.1) built on the CPU in f64 with exactly
//! the algorithm of `shaders/point_light_table.wgsl`, and sampled like the GPU samples it.
//!
//! G(h, a) = exp(beta a) F(h, theta) / h with theta = atan(a / h) and
//! F(h, theta) = integral_theta^{pi/2} exp(-beta h (tan + sec)) P_sigma(-sin) dtheta. With
//! r = sqrt(a^2 + h^2), a + r = h (tan + sec) and t = tan(theta / 2), the table stores
//! N = exp(beta (a + r)) F / (1 - t), and the look-up applies G = exp(-beta r) (1 - t) N / h.
//! exp(beta (a + r)) counts the attenuation from the point a (a + r -> 0 as a -> -inf), and
//! 1 - t ~ h / (2 a) is the tail's own 1/a fall-off as a -> +inf, so N is bounded and smooth:
//! the 1/h peak of a ray grazing the light, the step of width h across its closest approach
//! and the exponentials are all outside the interpolation.
//!
//! Layout: `size` x `size` texels, both edges on texel centres. Column j holds
//! c_j = -1 + 2 j / (size - 1), where tan(theta / 2) = sign(c) (1 - (1 - |c|)^2): near
//! uniform in theta round the light, finer as (1 - |c|)^2 towards theta = +-pi/2 (a >> h).
//! Row i holds h_i = D (i / (size - 1))^2: finer near the light, where F changes like h ln h.
//! Each row integrates over `CELLS` cells, equal in psi where sin(theta) is a 7th-degree
//! smooth step of psi (finer towards +-pi/2; 3-point Gauss-Legendre each), sums them from
//! the far end (every texel of a row shares those sums) and adds the partial cell from
//! theta_j in `PARTIAL_STEPS` sub-cells.

use crate::phase::p_sigma;
use epigraph_scene::medium::Medium;
use glam::DVec3;

/// Table width and height in texels (the GDC sample's 512).
pub const TABLE_SIZE: usize = 512;

/// Theta cells per row.
pub const CELLS: usize = 512;

/// Sub-cells of the partial cell from theta_j: where a >> h the whole integral lies in a
/// sliver next to pi/2 that decays like exp(-2 beta x), too steep for one 3-point rule.
pub const PARTIAL_STEPS: usize = 8;

/// Rows lie at h = D v^ROW_POWER for v uniform in [0, 1]: F(h) changes like h ln h near
/// the light, which is smooth in v only where the rows crowd towards h = 0.
pub const ROW_POWER: i32 = 3;

/// Columns lie at 1 - |tan(theta / 2)| = (1 - |c|)^COLUMN_POWER for c uniform in [-1, 1]:
/// the far tail (a >> h) fades where theta is within about beta h of pi/2, which needs
/// columns crowding towards the ends.
pub const COLUMN_POWER: i32 = 3;

/// Smallest h the look-up divides by, relative to D (a ray through the light).
pub const MIN_H: f64 = 1e-7;

/// 3-point Gauss-Legendre nodes and weights on [-1, 1].
const GAUSS3: [(f64, f64); 3] = [
    (-0.774_596_669_241_483_4, 5.0 / 9.0),
    (0.0, 8.0 / 9.0),
    (0.774_596_669_241_483_4, 5.0 / 9.0),
];

/// A built table: RGB N values, row-major (row = h index, column = theta index).
#[derive(Debug, Clone, PartialEq)]
pub struct PointLightTable {
    /// Texels per side (at least 2).
    pub size: usize,
    /// Range D: rows cover h in [0, D].
    pub range: f64,
    /// The medium's extinction, for the look-up's exp(beta a).
    pub beta: DVec3,
    /// N(h_i, theta_j) at `i * size + j`.
    pub texels: Vec<DVec3>,
}

/// Q(psi) = 16 + 29 psi + 20 psi^2 + 5 psi^3: 1 - sin(theta) = (1 - psi)^4 Q(psi) / 16 and
/// 1 + sin(theta) = (1 + psi)^4 Q(-psi) / 16 for the map below, so neither cancels.
fn q(psi: f64) -> f64 {
    16.0 + psi * (29.0 + psi * (20.0 + psi * 5.0))
}

/// The row integrand exp(offset - beta h (tan theta + sec theta)) P_sigma(-sin theta)
/// dtheta/dpsi at psi = 1 - om, where sin(theta) = (35 psi - 35 psi^3 + 21 psi^5 - 5 psi^7) / 16
/// (the 7th-degree smooth step): cells uniform in psi shrink as (1 -+ psi)^4 towards
/// theta = +-pi/2, where x = h tan(theta) runs off to infinity, and everything is algebraic
/// (Vulkan only requires sin and cos to 2^-11 absolute, too coarse for this table):
/// tan + sec = ((2 - om) / om)^2 sqrt(Q(-psi) / Q(psi)),
/// dtheta/dpsi = 35 om (2 - om) / sqrt(Q(psi) Q(-psi)).
/// om = 1 - psi is passed rather than psi so that near theta = pi/2 it keeps its relative
/// precision (in f32 on the GPU). The exponent is clamped at 0: `offset` is the exponent at
/// the texel's own theta, where the integral starts.
fn row_integrand(medium: &Medium, beta: DVec3, h: f64, om: f64, offset: DVec3) -> DVec3 {
    let psi = 1.0 - om;
    let (qp, qm) = (q(psi), q(-psi));
    let ratio = (2.0 - om) / om;
    let k = h * ratio * ratio * (qm / qp).sqrt();
    let p2 = psi * psi;
    let sin_theta = psi * (35.0 + p2 * (-35.0 + p2 * (21.0 - 5.0 * p2))) / 16.0;
    let jacobian = 35.0 * om * (2.0 - om) / (qp * qm).sqrt();
    let x = beta * k - offset;
    let attenuation = DVec3::new(decay(x.x), decay(x.y), decay(x.z));
    attenuation * p_sigma(medium, -sin_theta) * jacobian
}

/// exp(-x) for x >= 0, with exp(-0 * inf) = 1 (no extinction means no decay even at
/// theta = pi/2) and rounding below the texel's own exponent clamped.
fn decay(x: f64) -> f64 {
    if x.is_nan() {
        1.0
    } else {
        (-x.max(0.0)).exp()
    }
}

/// Bisection steps of `one_minus_psi_of` (the GPU runs the same count): enough for full
/// relative precision of 1 - |psi| down to about 1e-5.
pub const PSI_BISECTIONS: u32 = 48;

/// Full theta cells each texel integrates itself after its partial cell, before adding the
/// row's suffix sum: far from the light (beta (a + r) large) the integrand decays within
/// them, and the row's suffix, exp(beta (a + r)) smaller than the texel's value, may have
/// underflowed in f32.
pub const OWN_CELLS: usize = 8;

/// 1 - psi of column coordinate c: with t = tan(theta / 2) and
/// 1 - |t| = (1 - |c|)^COLUMN_POWER = v, 1 - |sin theta| = (1 - |t|)^2 / (1 + t^2)
/// = v^2 / (1 + (1 - v)^2), found by bisection on w = 1 - |psi| of w^4 Q(1 - w) / 16,
/// increasing in w.
fn one_minus_psi_of(c: f64) -> f64 {
    let v = (1.0 - c.abs()).powi(COLUMN_POWER);
    let target = v * v / (1.0 + (1.0 - v) * (1.0 - v));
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
    let w = 0.5 * (lo + hi);
    if c >= 0.0 {
        w
    } else {
        2.0 - w
    }
}

/// 3-point Gauss-Legendre integral of [`row_integrand`] over psi from 1 - `om0` to
/// 1 - `om1` (om0 >= om1).
fn cell(medium: &Medium, beta: DVec3, h: f64, om0: f64, om1: f64, offset: DVec3) -> DVec3 {
    let mid = 0.5 * (om0 + om1);
    let half = 0.5 * (om0 - om1);
    GAUSS3
        .iter()
        .map(|&(x, w)| row_integrand(medium, beta, h, mid + half * x, offset) * w)
        .sum::<DVec3>()
        * half
}

impl PointLightTable {
    /// h of row i: D (i / (size - 1))^ROW_POWER.
    pub fn row_h(&self, i: usize) -> f64 {
        let v = i as f64 / (self.size - 1) as f64;
        self.range * v.powi(ROW_POWER)
    }

    /// Column coordinate c of column j, in [-1, 1].
    pub fn column_c(&self, j: usize) -> f64 {
        -1.0 + 2.0 * j as f64 / (self.size - 1) as f64
    }

    /// a + r = h (1 + t) / (1 - t) of texel (row i, column j): how far the texel's ray runs
    /// past the light's foot and back to it (infinite on the last column).
    pub fn texel_a_plus_r(&self, i: usize, j: usize) -> f64 {
        let c = self.column_c(j);
        let v = (1.0 - c.abs()).powi(COLUMN_POWER);
        let (one_plus_t, one_minus_t) = if c >= 0.0 { (2.0 - v, v) } else { (v, 2.0 - v) };
        self.row_h(i) * one_plus_t / one_minus_t
    }

    /// N at texel (row i, column j).
    pub fn texel(&self, i: usize, j: usize) -> DVec3 {
        self.texels[i * self.size + j]
    }

    /// Builds the table for `medium` over range `range` with `size` texels per side (at
    /// least 2).
    pub fn build(medium: &Medium, range: f64, size: usize) -> Self {
        let size = size.max(2);
        let mut table = PointLightTable {
            size,
            range,
            beta: medium.extinction(),
            texels: Vec::with_capacity(size * size),
        };
        let beta = table.beta;
        let dp = 2.0 / CELLS as f64;
        // 1 - psi at cell boundary k.
        let om = |k: usize| 2.0 - k as f64 * dp;
        for i in 0..size {
            let h = table.row_h(i);
            // suffix[k] = integral from theta_k to pi/2.
            let mut suffix = vec![DVec3::ZERO; CELLS + 1];
            for k in (0..CELLS).rev() {
                suffix[k] = suffix[k + 1] + cell(medium, beta, h, om(k), om(k + 1), DVec3::ZERO);
            }
            for j in 0..size {
                let c = table.column_c(j);
                table.texels.push(texel_value(medium, h, c, &suffix));
            }
        }
        table
    }

    /// Bilinear look-up of N at (h, a) with clamp to edge, as the GPU's `linear_clamp`, at
    /// the coordinates of [`table_coordinates`].
    pub fn sample_n(&self, h: f64, a: f64) -> DVec3 {
        let n = self.size as f64;
        let (u, v) = table_coordinates(h, a, self.range);
        let x = (u * (n - 1.0)).clamp(0.0, n - 1.0);
        let y = (v * (n - 1.0)).clamp(0.0, n - 1.0);
        let (x0, y0) = (x.floor() as usize, y.floor() as usize);
        let (x1, y1) = ((x0 + 1).min(self.size - 1), (y0 + 1).min(self.size - 1));
        let (fx, fy) = (x - x0 as f64, y - y0 as f64);
        let row = |i| self.texel(i, x0) * (1.0 - fx) + self.texel(i, x1) * fx;
        row(y0) * (1.0 - fy) + row(y1) * fy
    }

    /// G(h, a) = exp(-beta r) (1 - t) N(h, theta_a) / h with N from [`Self::sample_n`],
    /// h at least `MIN_H` D and r = sqrt(a^2 + h^2).
    pub fn sample(&self, h: f64, a: f64) -> DVec3 {
        let h = h.max(MIN_H * self.range);
        let r = (a * a + h * h).sqrt();
        let w = one_minus_abs_t(h, a);
        let one_minus_t = if a >= 0.0 { w } else { 2.0 - w };
        (-self.beta * r).exp() * self.sample_n(h, a) * (one_minus_t / h)
    }
}

/// N = exp(beta (a + r)) F / (1 - t) at column coordinate c of a row at h whose suffix sums
/// are `suffix`, with a + r = h (1 + t) / (1 - t) and 1 - t written per sign of c so neither
/// cancels. The partial cell and [`OWN_CELLS`] cells integrate with the exponent counted from
/// the texel; the rest of the row is its suffix times exp(beta (a + r)). At theta = pi/2
/// (c = 1) N is its limit: 2 P_sigma(-1) through the light (h = 0; F ~ P_sigma(-1)
/// (pi/2 - theta), 1 - t ~ (pi/2 - theta) / 2), else 0.
fn texel_value(medium: &Medium, h: f64, c: f64, suffix: &[DVec3]) -> DVec3 {
    let beta = medium.extinction();
    let v = (1.0 - c.abs()).powi(COLUMN_POWER);
    if c >= 0.0 && v == 0.0 {
        return if h == 0.0 {
            2.0 * p_sigma(medium, -1.0)
        } else {
            DVec3::ZERO
        };
    }
    let (one_plus_t, one_minus_t) = if c >= 0.0 { (2.0 - v, v) } else { (v, 2.0 - v) };
    let offset = beta * (h * one_plus_t / one_minus_t);
    let dp = 2.0 / CELLS as f64;
    let om = |k: usize| 2.0 - k as f64 * dp;
    let om_a = one_minus_psi_of(c);
    let k = ((2.0 - om_a) / dp).floor().clamp(0.0, (CELLS - 1) as f64) as usize;
    let step = (om_a - om(k + 1)) / PARTIAL_STEPS as f64;
    let mut f: DVec3 = (0..PARTIAL_STEPS)
        .map(|m| {
            let o0 = om_a - m as f64 * step;
            cell(medium, beta, h, o0, o0 - step, offset)
        })
        .sum();
    let last = (k + 1 + OWN_CELLS).min(CELLS);
    for cell_k in k + 1..last {
        f += cell(medium, beta, h, om(cell_k), om(cell_k + 1), offset);
    }
    let scaled = |o: f64, s: f64| if s > 0.0 { (o + s.ln()).exp() } else { 0.0 };
    let rest = suffix[last];
    f += DVec3::new(
        scaled(offset.x, rest.x),
        scaled(offset.y, rest.y),
        scaled(offset.z, rest.z),
    );
    f / one_minus_t
}

/// Table coordinates (column, row) in [0, 1] of (h, a), the edge texel centres at 0 and 1:
/// column (c + 1) / 2 with 1 - |c| = sqrt(1 - |tan(theta / 2)|), where
/// 1 - |tan(theta / 2)| = h (r + |a| + h) / ((r + |a|) (r + h)) does not cancel for a >> h;
/// row sqrt(h / D).
pub fn table_coordinates(h: f64, a: f64, range: f64) -> (f64, f64) {
    let c = (1.0 - one_minus_abs_t(h, a).powf(1.0 / f64::from(COLUMN_POWER))).copysign(a);
    (
        0.5 * (c + 1.0),
        (h / range).powf(1.0 / f64::from(ROW_POWER)),
    )
}

/// 1 - |tan(theta / 2)| = h (r + |a| + h) / ((r + |a|) (r + h)), 1 at h = a = 0.
fn one_minus_abs_t(h: f64, a: f64) -> f64 {
    let r = (a * a + h * h).sqrt();
    let ra = r + a.abs();
    if ra > 0.0 {
        h * (ra + h) / (ra * (r + h))
    } else {
        1.0
    }
}

/// Largest relative error of the sampled table ([`PointLightTable::sample`]) against
/// [`crate::point::g_reference`] over a lattice of `grid` rows of h in (0, D] spaced as
/// the table's rows, each with `grid` + 1 values of a in [-D, D] uniform in theta, counting
/// values above `floor` times the largest reference value; returns (error, h, a).
pub fn max_relative_error(
    table: &PointLightTable,
    medium: &Medium,
    grid: usize,
    floor: f64,
) -> (f64, f64, f64) {
    let d = table.range;
    let mut points = Vec::new();
    for i in 1..=grid {
        let v = i as f64 / grid as f64;
        let h = d * v * v;
        for j in 0..=grid {
            let theta = -1.5 + 3.0 * j as f64 / grid as f64;
            let a = (h * theta.tan()).clamp(-d, d);
            points.push((h, a, crate::point::g_reference(medium, h, a)));
        }
    }
    let max = points.iter().map(|p| p.2.max_element()).fold(0.0, f64::max);
    let mut worst = (0.0, 0.0, 0.0);
    for &(h, a, reference) in &points {
        let got = table.sample(h, a);
        for c in 0..3 {
            if reference[c] > floor * max {
                let rel = ((got[c] - reference[c]) / reference[c]).abs();
                if rel > worst.0 {
                    worst = (rel, h, a);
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
            let (err, h, a) = max_relative_error(&table, &m, 40, 1e-6);
            assert!(
                err < 1e-3,
                "{phase:?}: relative error {err:e} at h = {h}, a = {a}"
            );
        }
    }

    #[test]
    fn rays_grazing_the_light_match_quadrature() {
        let m = medium(Phase::HenyeyGreenstein(0.5));
        let table = PointLightTable::build(&m, 60.0, TABLE_SIZE);
        for h in [1e-4, 1e-3, 0.011, 0.029] {
            for a in [-25.0, -3.0, -0.02, -0.005, 0.0, 0.003, 0.05, 2.0, 20.0] {
                let reference = crate::point::g_reference(&m, h, a);
                let rel = ((table.sample(h, a) - reference) / reference)
                    .abs()
                    .max_element();
                // The far tail of a ray almost through the light fades within about beta h
                // of theta = pi/2, between the last columns; there G is below 1e-3 of the
                // same ray's G at a = 0.
                let bound = if a > 1.0 && h < 0.01 { 1e-2 } else { 1e-3 };
                assert!(rel < bound, "h = {h}, a = {a}: relative error {rel:e}");
            }
        }
    }

    /// a at texel (i, j): h tan(theta) with tan(theta) = 2 t / (1 - t^2), t = tan(theta / 2).
    fn texel_a(table: &PointLightTable, i: usize, j: usize) -> f64 {
        let c = table.column_c(j);
        let u = 1.0 - c.abs();
        let t = (1.0 - u.powi(COLUMN_POWER)).copysign(c);
        table.row_h(i) * 2.0 * t / (1.0 - t * t)
    }

    #[test]
    fn sampling_at_texel_centres_returns_texels() {
        let m = medium(Phase::CornetteShanks(0.6));
        let table = PointLightTable::build(&m, 20.0, 32);
        for (i, j) in [(5, 17), (1, 3), (30, 20), (12, 1), (31, 16)] {
            let v = table.sample_n(table.row_h(i), texel_a(&table, i, j));
            let want = table.texel(i, j);
            assert!(
                (v - want).abs().max_element() < 1e-9 * want.max_element(),
                "texel ({i}, {j}): {v} vs {want}"
            );
        }
        // N is 0 on the column at theta = pi/2.
        assert_eq!(table.texel(7, 31).max_element(), 0.0);
    }
}
