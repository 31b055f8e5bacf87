//! Integration of a source along a ray, attenuated by the transmittance from the ray's origin, which is accumulated node by node with the rule's cumulative matrix.

use super::optical::{densities, extinction};
use super::quadrature::{GaussLegendre, MAX_NODES};
use super::ray::{height_at, radius_at};
use crate::planet::Atmosphere;
use glam::DVec3;

/// What the source sees at a node.
#[derive(Debug, Clone, Copy)]
pub(super) struct Sample {
    /// The node's planet-space position.
    pub position: DVec3,
    /// Its distance from the planet's centre.
    pub radius: f64,
    /// The density factors there (Rayleigh, Mie, ozone).
    pub density: [f64; 3],
}

/// Integrates T(origin -> t) c(t) e^(-d(t)) dt over the segments between consecutive `cuts` of
/// the ray `origin + t dir` (radius `r`, cosine `mu` at the origin), with `gl`'s nodes on
/// each, where `source` gives (c, d) at a node: a coefficient and an extra optical depth (the
/// sun's, say) taken in the same exponential. Returns the integral and the transmittance over
/// the whole. The optical depth to each node is the depth to its segment's start plus the
/// rule's cumulative matrix applied to the extinction at the segment's nodes.
#[allow(clippy::too_many_arguments)]
pub(super) fn march(
    atm: &Atmosphere,
    gl: &GaussLegendre,
    origin: DVec3,
    dir: DVec3,
    r: f64,
    mu: f64,
    cuts: &[f64],
    mut source: impl FnMut(&Sample) -> (DVec3, DVec3),
) -> (DVec3, DVec3) {
    let n = gl.len();
    let g = atm.ground_radius;
    let mut tau = DVec3::ZERO;
    let mut sum = DVec3::ZERO;
    let mut ext = [DVec3::ZERO; MAX_NODES];
    let mut samples = [Sample {
        position: DVec3::ZERO,
        radius: 0.0,
        density: [0.0; 3],
    }; MAX_NODES];
    for pair in cuts.windows(2) {
        let (a, len) = (pair[0], pair[1] - pair[0]);
        for i in 0..n {
            let t = a + len * gl.nodes[i];
            let density = densities(atm, height_at(r, mu, t, g));
            ext[i] = extinction(atm, density);
            samples[i] = Sample {
                position: origin + dir * t,
                radius: radius_at(r, mu, t),
                density,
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
                sum += c * (-(tau + partial * len + d)).exp() * (len * gl.weights[i]);
            }
        }
        let whole = gl
            .weights
            .iter()
            .zip(&ext)
            .fold(DVec3::ZERO, |acc, (w, e)| acc + *e * *w);
        tau += whole * len;
    }
    (sum, (-tau).exp())
}
