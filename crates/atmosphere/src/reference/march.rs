//! Integration of a source along a ray, attenuated by the transmittance from the ray's origin, which is accumulated node by node with the rule's cumulative matrix.

use super::exp::exp_neg3;
use super::optical::{densities, extinction};
use super::quadrature::{GaussLegendre, MAX_NODES};
use super::ray::diff_sq;
use crate::planet::Atmosphere;
use glam::DVec3;

/// How a segment's nodes are placed: evenly by the rule, or crowded towards an end where the
/// integrand changes like the square root of the distance from it (a ray meeting the ground,
/// where the horizon's dip opens like the square root of the height).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Grade {
    /// t = a + len x.
    Even,
    /// t = a + len x^2: crowded towards the start.
    Start,
    /// t = a + len (1 - (1 - x)^2): crowded towards the end.
    End,
    /// t = a + len (3 x^2 - 2 x^3): crowded towards both ends.
    Both,
}

impl Grade {
    /// The fraction of the segment at rule coordinate x, and its derivative.
    #[inline]
    pub fn map(self, x: f64) -> (f64, f64) {
        match self {
            Grade::Even => (x, 1.0),
            Grade::Start => (x * x, 2.0 * x),
            Grade::End => (1.0 - (1.0 - x) * (1.0 - x), 2.0 * (1.0 - x)),
            Grade::Both => (x * x * (3.0 - 2.0 * x), 6.0 * x * (1.0 - x)),
        }
    }
}

/// What the source sees at a node.
#[derive(Debug, Clone, Copy)]
pub(super) struct Sample {
    /// The node's planet-space position.
    pub position: DVec3,
    /// Its distance from the planet's centre.
    pub radius: f64,
    /// The density factors there (Rayleigh, Mie, ozone).
    pub density: [f64; 3],
    /// The node's segment: its start, length and grading along the ray.
    pub segment: (f64, f64, Grade),
    /// The node's index within its segment.
    pub node: usize,
}

/// Integrates T(origin -> t) c(t) e^(-d(t)) dt over the segments between consecutive `cuts` of
/// the ray `origin + t dir` (radius `r`, cosine `mu` at the origin), with `gl`'s nodes on
/// each, where `source` gives (c, d) at a node: a coefficient and an extra optical depth (the
/// sun's, say) taken in the same exponential. The first and last segments are graded by
/// `ends`. Returns the integral and the transmittance over the whole. The optical depth to
/// each node is the depth to its segment's start plus the rule's cumulative matrix applied to
/// the extinction at the segment's nodes.
#[allow(clippy::too_many_arguments)]
pub(super) fn march(
    atm: &Atmosphere,
    gl: &GaussLegendre,
    origin: DVec3,
    dir: DVec3,
    r: f64,
    mu: f64,
    cuts: &[f64],
    ends: (Grade, Grade),
    mut source: impl FnMut(&Sample) -> (DVec3, DVec3),
) -> (DVec3, DVec3) {
    let n = gl.len();
    let g = atm.ground_radius;
    let mut tau = DVec3::ZERO;
    let mut sum = DVec3::ZERO;
    let mut ext = [DVec3::ZERO; MAX_NODES];
    let mut weights = [0.0; MAX_NODES];
    let mut samples = [Sample {
        position: DVec3::ZERO,
        radius: 0.0,
        density: [0.0; 3],
        segment: (0.0, 0.0, Grade::Even),
        node: 0,
    }; MAX_NODES];
    let last = cuts.len().saturating_sub(2);
    for (k, pair) in cuts.windows(2).enumerate() {
        let (a, len) = (pair[0], pair[1] - pair[0]);
        let grade = match (k == 0, k == last) {
            (true, true) => match ends {
                (Grade::Even, end) => end,
                (start, Grade::Even) => start,
                _ => Grade::Both,
            },
            (true, false) => ends.0,
            (false, true) => ends.1,
            (false, false) => Grade::Even,
        };
        for i in 0..n {
            let (u, du) = grade.map(gl.nodes[i]);
            let t = a + len * u;
            weights[i] = gl.weights[i] * du;
            // r_t^2 - r^2 = t (t + 2 r mu): one square root gives radius and height.
            let q = t * (t + 2.0 * r * mu);
            let radius = (r * r + q).max(0.0).sqrt();
            let height = (diff_sq(r, g) + q) / (radius + g);
            let density = densities(atm, height);
            // In the rule's coordinate the extinction carries the mapping's derivative.
            ext[i] = extinction(atm, density) * du;
            samples[i] = Sample {
                position: origin + dir * t,
                radius,
                density,
                segment: (a, len, grade),
                node: i,
            };
        }
        for i in 0..n {
            let row = &gl.cumulative[i * n..(i + 1) * n];
            let partial = row
                .iter()
                .zip(&ext)
                .fold(DVec3::ZERO, |acc, (w, e)| acc + *e * *w);
            let (c, d) = source(&samples[i]);
            if c != DVec3::ZERO {
                sum += c * exp_neg3(tau + partial * len + d) * (len * weights[i]);
            }
        }
        let whole = gl
            .weights
            .iter()
            .zip(&ext)
            .fold(DVec3::ZERO, |acc, (w, e)| acc + *e * *w);
        tau += whole * len;
    }
    (sum, exp_neg3(tau))
}
