//! The second order: along the view ray, the single-scattered light arriving from every direction scattered once more towards the eye; and, where the ray ends on the ground, the single-scattered sky reflected there.

use super::arriving::{min_scale_height, Arrival, ArrivalCounts};
use super::grading::{cuts, Present, Scheme};
use super::march::{march, Grade};
use super::optical::lift;
use super::quadrature::rule;
use super::ray::{height_at, shell_span};
use super::single::sun_cuts;
use super::sphere::SphereCounts;
use super::sun_table::sun_table;
use crate::planet::Atmosphere;
use glam::DVec3;
use std::f64::consts::PI;

/// The quadrature counts of the second order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Counts {
    /// Cuts of the view ray, where the second scattering happens, and the nodes per segment at
    /// which the light arriving there is integrated over directions.
    pub outer: Scheme,
    /// Nodes per segment of the view ray integrating the densities and the transmittance,
    /// with the arriving light interpolated from the `outer` nodes.
    pub outer_fine: usize,
    /// How the arriving light is integrated at each of those nodes.
    pub arrival: ArrivalCounts,
}

impl Counts {
    /// The counts [`super::sky_radiance`] uses: within about 0.4% of much finer ones over a
    /// spread of eyes, views and suns on both test planets, and about 40 ms a ray in release.
    pub const STANDARD: Counts = Counts {
        outer: Scheme {
            step: 8.0,
            growth: 2.0,
            max_depth: 4.0,
            nodes: 3,
            ground_levels: 2,
        },
        outer_fine: 8,
        arrival: ArrivalCounts {
            rays: Scheme {
                step: 3.5,
                growth: 0.6,
                max_depth: 3.0,
                nodes: 3,
                ground_levels: 0,
            },
            limb: Scheme {
                step: 5.0,
                growth: 0.7,
                max_depth: f64::INFINITY,
                nodes: 0,
                ground_levels: 0,
            },
            angle_ratio: 4.0,
            peak_share: 1e-3,
            sphere: SphereCounts {
                theta_nodes: 3,
                phi_nodes: 4,
                peak_theta_nodes: 3,
                peak_phi_nodes: 3,
                phi_segments: 3,
                ring_peak_limit: 0.5,
                peak_cuts: &[0.7, 2.5],
            },
        },
    };

    /// Twice the nodes of every rule (the cuts unchanged).
    #[cfg(test)]
    pub fn doubled(&self) -> Counts {
        let twice = |s: Scheme| Scheme {
            nodes: (s.nodes * 2).min(super::quadrature::MAX_NODES),
            ..s
        };
        let sphere = &self.arrival.sphere;
        Counts {
            outer: twice(self.outer),
            outer_fine: (self.outer_fine * 2).min(super::quadrature::MAX_NODES),
            arrival: ArrivalCounts {
                rays: twice(self.arrival.rays),
                sphere: SphereCounts {
                    theta_nodes: sphere.theta_nodes * 2,
                    phi_nodes: sphere.phi_nodes * 2,
                    peak_theta_nodes: sphere.peak_theta_nodes * 2,
                    peak_phi_nodes: sphere.peak_phi_nodes * 2,
                    ..*sphere
                },
                ..self.arrival
            },
        }
    }
}

/// The Lagrange basis polynomial of node `j` of `nodes` at `x`.
fn lagrange(nodes: &[f64], j: usize, x: f64) -> f64 {
    nodes
        .iter()
        .enumerate()
        .filter(|&(k, _)| k != j)
        .map(|(_, &xk)| (x - xk) / (nodes[j] - xk))
        .product()
}

/// The second-order radiance towards `origin` from along unit `dir` up to `limit`: light
/// scattered twice in the atmosphere, or reflected by the ground and then scattered, and (with
/// `with_ground`, where the span ends on the ground) scattered and then reflected there.
///
/// The view ray is cut like the first order's (with the shadow's edges, since the aureole
/// vanishes in the planet's shadow); on each segment the phase-weighted light arriving over
/// the sphere of directions is found at `counts.outer` nodes and interpolated to the finer
/// nodes that integrate it against the scattering coefficients and the transmittance from
/// the eye. Segments that end on or start near the ground crowd their nodes towards it: the
/// arriving light changes like the square root of the height there, as the horizon dips.
pub(super) fn second_order(
    atm: &Atmosphere,
    origin: DVec3,
    dir: DVec3,
    sun: DVec3,
    limit: f64,
    with_ground: bool,
    counts: &Counts,
) -> DVec3 {
    let (g, top) = (atm.ground_radius, atm.top_radius);
    let length = origin.length();
    let r = lift(atm, length);
    let mu = (origin.dot(dir) / length).clamp(-1.0, 1.0);
    let Some(span) = shell_span(g, top, r, mu, limit) else {
        return DVec3::ZERO;
    };
    let table = sun_table(atm);
    let mut arrival = Arrival::new(atm, &table, &counts.arrival, sun);
    let present = Present::of(atm);
    let profiles = present.profiles();
    let (mut levels, mut extra, mut outer_cuts) = (Vec::new(), Vec::new(), Vec::new());
    let scheme = &counts.outer;
    sun_cuts(
        atm,
        profiles,
        scheme,
        origin,
        dir,
        sun,
        &span,
        &mut levels,
        &mut extra,
    );
    cuts(
        g,
        top,
        profiles,
        Some(atm),
        scheme,
        r,
        mu,
        &span,
        &extra,
        &mut outer_cuts,
    );
    let (coarse, fine) = (rule(counts.outer.nodes), rule(counts.outer_fine));
    let m = coarse.len();
    let basis: Vec<f64> = fine
        .nodes
        .iter()
        .flat_map(|&x| (0..m).map(move |j| lagrange(&coarse.nodes, j, x)))
        .collect();
    let low = 0.02 * counts.outer.step * min_scale_height(atm);
    let ends = (
        if height_at(r, mu, span.start, g) < low {
            Grade::Start
        } else {
            Grade::Even
        },
        if span.ground { Grade::End } else { Grade::Even },
    );
    let mut at_coarse = vec![(DVec3::ZERO, DVec3::ZERO); m];
    let (sum, transmittance) = march(atm, fine, origin, dir, r, mu, &outer_cuts, ends, |s| {
        let (a, len, grade) = s.segment;
        if s.node == 0 {
            for (slot, &x) in at_coarse.iter_mut().zip(&coarse.nodes) {
                let t = a + len * grade.map(x).0;
                *slot = arrival.phase_weighted(origin + dir * t, dir);
            }
        }
        let weights = &basis[s.node * m..(s.node + 1) * m];
        let (rayleigh, mie) = weights
            .iter()
            .zip(&at_coarse)
            .fold((DVec3::ZERO, DVec3::ZERO), |(ar, am), (w, (ir, im))| {
                (ar + *ir * *w, am + *im * *w)
            });
        let c = atm.rayleigh * s.density[0] * rayleigh + mie * (atm.mie_scattering * s.density[1]);
        (c, DVec3::ZERO)
    });
    let mut radiance = sum;
    if with_ground && span.ground && atm.ground_albedo != DVec3::ZERO {
        let point = origin + dir * span.end;
        radiance += transmittance * atm.ground_albedo / PI * arrival.sky_irradiance(point);
    }
    radiance
}
