//! The second order: at nodes along the view ray, the single-scattered radiance arriving from every direction, weighted by the phase functions, scattered once more towards the eye; and the sky's single-scattered light reflected by the ground where the ray ends.

use super::grading::{cuts, height_cuts, Present, Scheme};
#[cfg(test)]
use std::sync::atomic::{AtomicUsize, Ordering};

/// Test-only tallies: outer nodes, directions, inner nodes.
#[cfg(test)]
pub(super) static COUNTERS: [AtomicUsize; 3] = [const { AtomicUsize::new(0) }; 3];
use super::march::march;
use super::optical::lift;
use super::phase;
use super::quadrature::rule;
use super::ray::shell_span;
use super::single::{single_scattering, RayLight, Scratch};
use super::sphere::{sphere_rule, Peak, SphereCounts};
use super::sun_table::{sun_table, SunTable};
use crate::planet::Atmosphere;
use glam::DVec3;
use std::f64::consts::PI;

/// The quadrature counts of the second order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Counts {
    /// Cuts and nodes of the view ray, where the second scattering happens.
    pub outer: Scheme,
    /// Cuts and nodes of the rays along which the first scattering is integrated.
    pub inner: Scheme,
    /// The grading of the limb's polar cuts (its nodes unused).
    pub limb: Scheme,
    /// The rule over the directions of the first-order light at each outer node.
    pub sphere: SphereCounts,
}

impl Counts {
    /// The counts [`super::sky_radiance`] uses.
    pub const STANDARD: Counts = Counts {
        outer: Scheme {
            step: 3.0,
            growth: 0.5,
            max_depth: 1.5,
            nodes: 4,
        },
        inner: Scheme {
            step: 3.0,
            growth: 0.5,
            max_depth: 1.5,
            nodes: 4,
        },
        limb: Scheme {
            step: 3.0,
            growth: 0.5,
            max_depth: f64::INFINITY,
            nodes: 0,
        },
        sphere: SphereCounts {
            theta_nodes: 3,
            phi_nodes: 3,
            phi_segments: 4,
            ring_peak_limit: 0.8,
            peak_cuts: [0.5, 1.5, 4.0],
        },
    };

    /// Twice the nodes of every rule.
    #[cfg(test)]
    pub fn doubled(&self) -> Counts {
        let twice = |s: Scheme| Scheme {
            nodes: (s.nodes * 2).min(super::quadrature::MAX_NODES),
            ..s
        };
        Counts {
            outer: twice(self.outer),
            inner: twice(self.inner),
            limb: self.limb,
            sphere: SphereCounts {
                theta_nodes: self.sphere.theta_nodes * 2,
                phi_nodes: self.sphere.phi_nodes * 2,
                ..self.sphere
            },
        }
    }

    /// Half the segments' lengths and twice the nodes of every rule: a reference for the
    /// counts' own error.
    #[cfg(test)]
    pub fn refined(&self) -> Counts {
        let finer = |s: Scheme| Scheme {
            step: s.step / 2.0,
            growth: s.growth / 2.0,
            max_depth: s.max_depth / 2.0,
            nodes: (s.nodes * 2).min(super::quadrature::MAX_NODES),
        };
        Counts {
            outer: finer(self.outer),
            inner: finer(self.inner),
            limb: finer(self.limb),
            sphere: SphereCounts {
                theta_nodes: self.sphere.theta_nodes * 2,
                phi_nodes: self.sphere.phi_nodes * 2,
                phi_segments: self.sphere.phi_segments * 2,
                ring_peak_limit: self.sphere.ring_peak_limit * 2.0,
                ..self.sphere
            },
        }
    }
}

/// [`SecondOrder::polar_cuts`] for the tests.
#[cfg(test)]
pub(super) fn polar_cuts_for_test(atm: &Atmosphere, counts: &Counts, r: f64) -> Vec<f64> {
    let table = sun_table(atm);
    let second = SecondOrder {
        atm,
        table: &table,
        counts,
        sun: DVec3::Y,
        rule: Vec::new(),
        scratch: Scratch::default(),
    };
    second.polar_cuts(r)
}

/// The local frame of a rule over directions at `x`: its up, and the horizontal direction of
/// the sun (of world x, or z, where the sun is within 1e-6 of the zenith or nadir).
fn frame(x: DVec3, sun: DVec3) -> (DVec3, DVec3) {
    let up = x.normalize();
    let across = |v: DVec3| {
        let a = v - up * v.dot(up);
        (a.length() > 1e-6).then(|| a.normalize())
    };
    let east = across(sun)
        .or_else(|| across(DVec3::X))
        .unwrap_or_else(|| across(DVec3::Z).expect("x and z are not both along up"));
    (up, east)
}

struct SecondOrder<'a> {
    atm: &'a Atmosphere,
    table: &'a SunTable,
    counts: &'a Counts,
    sun: DVec3,
    rule: Vec<(DVec3, f64)>,
    scratch: Scratch,
}

impl SecondOrder<'_> {
    /// The single scattering (and sunlit ground) seen from `x` along `dir`, the sun's
    /// transmittance from the table.
    fn first_order(&mut self, x: DVec3, dir: DVec3) -> RayLight {
        let table = self.table;
        let light = single_scattering(
            self.atm,
            &self.counts.inner,
            x,
            dir,
            self.sun,
            f64::INFINITY,
            true,
            |p, radius| table.depth(radius, (p.dot(self.sun) / p.length()).clamp(-1.0, 1.0)),
            &mut self.scratch,
        );
        #[cfg(test)]
        COUNTERS[2].fetch_add(
            self.scratch.cuts().len().saturating_sub(1) * self.counts.inner.nodes,
            Ordering::Relaxed,
        );
        light
    }

    /// Polar angles (from up, at radius `r`) where the rule over directions is cut: the
    /// ground's horizon, a few angles graded below it towards the ground's grazing rays, and
    /// above it the directions whose rays graze the heights graded from the ground (the limb).
    fn polar_cuts(&self, r: f64) -> Vec<f64> {
        let g = self.atm.ground_radius;
        // Below the horizontal, the ray of polar angle theta grazes radius r sin(theta).
        let grazing = |radius: f64| PI - (radius / r).clamp(0.0, 1.0).asin();
        let horizon = grazing(g);
        let mut out = vec![horizon];
        out.extend([0.01, 0.05, 0.2].map(|f| horizon + (PI - horizon) * f));
        let mut levels = Vec::new();
        height_cuts(
            Present::of(self.atm).profiles(),
            &self.counts.limb,
            0.0,
            r - g,
            &mut levels,
        );
        out.extend(levels.iter().map(|&h| grazing(g + h)));
        out
    }

    fn peaks(&self, view: Option<DVec3>) -> Vec<Peak> {
        if self.atm.mie_scattering == 0.0 {
            return Vec::new();
        }
        let width = phase::mie_peak_width(self.atm.mie_g);
        std::iter::once(self.sun)
            .chain(view)
            .map(|dir| Peak { dir, width })
            .collect()
    }

    /// At `x`, the first-order radiance from every direction weighted by the Rayleigh and
    /// the Mie phase functions towards `view`: (Rayleigh RGB, Mie RGB), per steradian.
    fn incoming(&mut self, x: DVec3, view: DVec3) -> (DVec3, DVec3) {
        let (up, east) = frame(x, self.sun);
        let r = lift(self.atm, x.length());
        let thetas = self.polar_cuts(r);
        let peaks = self.peaks(Some(view));
        let mut rule = std::mem::take(&mut self.rule);
        rule.clear();
        sphere_rule(
            up,
            east,
            (0.0, PI),
            &thetas,
            &peaks,
            &self.counts.sphere,
            &mut rule,
        );
        #[cfg(test)]
        {
            COUNTERS[0].fetch_add(1, Ordering::Relaxed);
            COUNTERS[1].fetch_add(rule.len(), Ordering::Relaxed);
        }
        let (mut rayleigh, mut mie) = (DVec3::ZERO, DVec3::ZERO);
        for &(dir, w) in &rule {
            let light = self.first_order(x, dir).radiance * w;
            let c = dir.dot(view);
            rayleigh += light * phase::rayleigh(c);
            mie += light * phase::mie(c, self.atm.mie_g);
        }
        self.rule = rule;
        (rayleigh, mie)
    }

    /// The irradiance of the ground at `point` from the single-scattered sky.
    fn sky_irradiance(&mut self, point: DVec3) -> DVec3 {
        let (up, east) = frame(point, self.sun);
        let peaks = self.peaks(None);
        let mut rule = std::mem::take(&mut self.rule);
        rule.clear();
        sphere_rule(
            up,
            east,
            (0.0, PI / 2.0),
            &[],
            &peaks,
            &self.counts.sphere,
            &mut rule,
        );
        let mut sum = DVec3::ZERO;
        for &(dir, w) in &rule {
            sum += self.first_order(point, dir).radiance * (w * dir.dot(up));
        }
        self.rule = rule;
        sum
    }
}

/// The second-order radiance towards `origin` from along unit `dir` up to `limit`: light
/// scattered twice in the atmosphere, or reflected by the ground and then scattered, and (with
/// `with_ground`, where the span ends on the ground) scattered and then reflected there.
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
    let mut second = SecondOrder {
        atm,
        table: &table,
        counts,
        sun,
        rule: Vec::new(),
        scratch: Scratch::default(),
    };
    let mut outer_cuts = Vec::new();
    cuts(
        g,
        top,
        Present::of(atm).profiles(),
        Some(atm),
        &counts.outer,
        r,
        mu,
        &span,
        &[],
        &mut outer_cuts,
    );
    let (sum, transmittance) = march(
        atm,
        rule(counts.outer.nodes),
        origin,
        dir,
        r,
        mu,
        &outer_cuts,
        |s| {
            if s.density[0] == 0.0 && s.density[1] == 0.0 {
                return (DVec3::ZERO, DVec3::ZERO);
            }
            let (rayleigh, mie) = second.incoming(s.position, dir);
            let c =
                atm.rayleigh * s.density[0] * rayleigh + mie * (atm.mie_scattering * s.density[1]);
            (c, DVec3::ZERO)
        },
    );
    let mut radiance = sum;
    if with_ground && span.ground && atm.ground_albedo != DVec3::ZERO {
        let point = origin + dir * span.end;
        radiance += transmittance * atm.ground_albedo / PI * second.sky_irradiance(point);
    }
    radiance
}
