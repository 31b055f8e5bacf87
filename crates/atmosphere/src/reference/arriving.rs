//! The single-scattered light arriving at a point from every direction, integrated over the sphere of directions with the phase functions (for the second order) or the cosine (for the ground's irradiance).

use super::grading::{height_cuts, Present, Scheme};
use super::optical::{densities, lift};
use super::phase;
use super::single::{single_scattering, RayLight, Scratch};
use super::sphere::{sphere_rule, Peak, SphereCounts};
use super::sun_table::SunTable;
use crate::planet::{Atmosphere, Profile};
use glam::DVec3;
use std::f64::consts::PI;

/// How finely the light arriving at a point is integrated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct ArrivalCounts {
    /// Cuts and nodes of the rays along which the first scattering is integrated.
    pub rays: Scheme,
    /// The grading of the limb's polar cuts: the directions grazing these heights (its nodes
    /// unused).
    pub limb: Scheme,
    /// The ratio of the geometric polar cuts below the horizon and above the horizontal.
    pub angle_ratio: f64,
    /// Mie's share of the scattering at the point below which the phase function's peak
    /// towards the eye is not graded.
    pub peak_share: f64,
    /// The rule over directions.
    pub sphere: SphereCounts,
}

/// The smallest scale height of the exponential profiles present (the thickness if none).
pub(super) fn min_scale_height(atm: &Atmosphere) -> f64 {
    Present::of(atm)
        .profiles()
        .iter()
        .filter_map(|p| match *p {
            Profile::Exponential { scale_height } => Some(scale_height),
            _ => None,
        })
        .fold(atm.thickness(), f64::min)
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

/// Integrates the first-order light arriving at points of one atmosphere under one sun, the
/// sun's transmittance along its rays taken from the table.
pub(super) struct Arrival<'a> {
    atm: &'a Atmosphere,
    table: &'a SunTable,
    counts: &'a ArrivalCounts,
    sun: DVec3,
    rule: Vec<(DVec3, f64)>,
    scratch: Scratch,
}

impl<'a> Arrival<'a> {
    pub fn new(
        atm: &'a Atmosphere,
        table: &'a SunTable,
        counts: &'a ArrivalCounts,
        sun: DVec3,
    ) -> Arrival<'a> {
        Arrival {
            atm,
            table,
            counts,
            sun,
            rule: Vec::new(),
            scratch: Scratch::default(),
        }
    }

    /// The single scattering (and the sunlit ground) seen from `x` along `dir`.
    fn first_order(&mut self, x: DVec3, dir: DVec3) -> RayLight {
        let (table, sun) = (self.table, self.sun);
        single_scattering(
            self.atm,
            &self.counts.rays,
            x,
            dir,
            sun,
            f64::INFINITY,
            true,
            |p, radius| table.depth(radius, (p.dot(sun) / radius).clamp(-1.0, 1.0)),
            &mut self.scratch,
        )
    }

    /// Polar angles (from up, at radius `r`) where the rule over directions is cut: the
    /// ground's horizon; geometric cuts below it, where the rays' lengths to the ground
    /// change like the square root of the angle from the horizon and then like 1 / depression;
    /// geometric cuts above the horizontal, where the path through the lowest scale height
    /// changes over the Chapman angle sqrt(2 H / r) and then like 1 / elevation; and between
    /// the horizontal and the horizon the directions grazing the limb's graded heights.
    fn polar_cuts(&self, r: f64) -> Vec<f64> {
        let g = self.atm.ground_radius;
        // Below the horizontal, the ray of polar angle theta grazes radius r sin(theta).
        let grazing = |radius: f64| PI - (radius / r).clamp(0.0, 1.0).asin();
        let horizon = grazing(g);
        let mut out = vec![horizon];
        let q = self.counts.angle_ratio;
        assert!(q > 1.0, "geometric cuts need a ratio above 1");
        // From the horizon down to a quarter of its depression, at least three.
        let stop = (0.25 * (horizon - PI / 2.0)).max(1e-4);
        let mut below = PI - horizon;
        for k in 0.. {
            below /= q;
            if k >= 3 && below < stop {
                break;
            }
            out.push(horizon + below);
        }
        let mut elevation = 0.25 * (2.0 * min_scale_height(self.atm) / r).sqrt();
        while elevation < 0.6 {
            out.push(PI / 2.0 - elevation);
            elevation *= q;
        }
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

    /// The peaks of the integrand over directions at `x`: about the sun (Mie's aureole, and
    /// the sunlit side of the limb in twilight) always where there is Mie scattering, and
    /// about `view` (the Mie phase function towards the eye) where Mie's share of the
    /// scattering at `x` exceeds `peak_share`; below it the unresolved peak weighs less than
    /// that share of the light.
    fn peaks(&self, x: DVec3, view: Option<DVec3>) -> Vec<Peak> {
        let atm = self.atm;
        if atm.mie_scattering == 0.0 {
            return Vec::new();
        }
        let width = phase::mie_peak_width(atm.mie_g);
        let mut out = vec![Peak {
            dir: self.sun,
            width,
        }];
        if let Some(view) = view {
            let d = densities(atm, lift(atm, x.length()) - atm.ground_radius);
            let (rayleigh, mie) = (atm.rayleigh.min_element() * d[0], atm.mie_scattering * d[1]);
            if mie > self.counts.peak_share * (rayleigh + mie) {
                out.push(Peak { dir: view, width });
            }
        }
        out
    }

    /// At `x`, the first-order radiance from every direction weighted by the Rayleigh and
    /// the Mie phase functions towards `view` (the unit direction from the eye): (Rayleigh
    /// RGB, Mie RGB), the integrals over the sphere of directions.
    pub fn phase_weighted(&mut self, x: DVec3, view: DVec3) -> (DVec3, DVec3) {
        let (up, east) = frame(x, self.sun);
        let thetas = self.polar_cuts(lift(self.atm, x.length()));
        let peaks = self.peaks(x, Some(view));
        let mut rule = std::mem::take(&mut self.rule);
        rule.clear();
        let counts = &self.counts.sphere;
        sphere_rule(up, east, (0.0, PI), &thetas, &peaks, counts, &mut rule);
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

    /// The irradiance of the ground at `point` from the single-scattered sky: the cosine-
    /// weighted integral over the upper hemisphere.
    pub fn sky_irradiance(&mut self, point: DVec3) -> DVec3 {
        let (up, east) = frame(point, self.sun);
        // The cuts above the horizontal (those below fall outside the hemisphere).
        let thetas = self.polar_cuts(lift(self.atm, point.length()));
        let peaks = self.peaks(point, None);
        let mut rule = std::mem::take(&mut self.rule);
        rule.clear();
        let counts = &self.counts.sphere;
        sphere_rule(
            up,
            east,
            (0.0, PI / 2.0),
            &thetas,
            &peaks,
            counts,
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
