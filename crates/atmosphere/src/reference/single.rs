//! Single scattering along a ray: sunlight scattered once towards the eye, and the sunlit ground seen at the ray's end.

use super::exp::exp_neg3;
use super::grading::{cuts, height_cuts, Present, Scheme};
use super::march::{march, Grade};
use super::optical::{lift, sun_depth_at, SUN_SCHEME};
use super::phase;
use super::quadrature::rule;
use super::ray::{shell_span, Span, SunCylinders};
use crate::planet::{Atmosphere, Profile};
use glam::DVec3;
use std::f64::consts::PI;

/// The cuts and nodes of the first order's view rays: segments of two scale heights near the
/// ray's lowest point, growing to 0.3 of their height above it farther up, at most 1 optical
/// depth, 8 nodes each.
pub(super) const FIRST_ORDER_SCHEME: Scheme = Scheme {
    step: 2.0,
    growth: 0.3,
    max_depth: 1.0,
    nodes: 8,
    ground_levels: 0,
};

/// Buffers reused from ray to ray.
#[derive(Debug, Default)]
pub(super) struct Scratch {
    cuts: Vec<f64>,
    extra: Vec<f64>,
    levels: Vec<f64>,
}

/// Fills `out` with the cuts where the ray towards the sun from the view ray's points grazes
/// the ground (the edge of the planet's shadow) and where its lowest point is at the heights
/// graded from the ground, so that the sun's transmittance, which changes with that lowest
/// height, is smooth on each segment. Only points on the night side of the terminator plane
/// have such a lowest point.
#[allow(clippy::too_many_arguments)]
pub(super) fn sun_cuts(
    atm: &Atmosphere,
    profiles: &[Profile],
    scheme: &Scheme,
    origin: DVec3,
    dir: DVec3,
    sun: DVec3,
    span: &Span,
    levels: &mut Vec<f64>,
    out: &mut Vec<f64>,
) {
    out.clear();
    let night = |t: f64| (origin + dir * t).dot(sun) < 0.0;
    if !night(span.start) && !night(span.end) {
        return;
    }
    levels.clear();
    levels.push(0.0);
    height_cuts(profiles, scheme, 0.0, atm.thickness(), levels);
    let cylinders = SunCylinders::new(origin, dir, sun);
    for &level in levels.iter() {
        let crossings = cylinders.crossings(atm.ground_radius + level, span.start, span.end);
        out.extend(crossings.iter().flatten());
    }
}

/// What one ray gathers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct RayLight {
    /// Radiance towards the ray's origin.
    pub radiance: DVec3,
    /// Transmittance over the integrated span.
    pub transmittance: DVec3,
}

/// Single scattering along `origin + t dir` (unit `dir`, the origin not below the ground) over
/// its span in the atmosphere up to `limit`, with `scheme`'s cuts (and the shadow's) and
/// nodes; `sun_depth(position, radius)` gives the optical depth towards the sun, `None` in the
/// planet's shadow. With `with_ground`, a span ending on the ground adds the Lambertian
/// reflection of the direct sun there.
#[allow(clippy::too_many_arguments)]
pub(super) fn single_scattering(
    atm: &Atmosphere,
    scheme: &Scheme,
    origin: DVec3,
    dir: DVec3,
    sun: DVec3,
    limit: f64,
    with_ground: bool,
    mut sun_depth: impl FnMut(DVec3, f64) -> Option<DVec3>,
    scratch: &mut Scratch,
) -> RayLight {
    let (g, top) = (atm.ground_radius, atm.top_radius);
    let length = origin.length();
    let r = lift(atm, length);
    let mu = (origin.dot(dir) / length).clamp(-1.0, 1.0);
    let Some(span) = shell_span(g, top, r, mu, limit) else {
        return RayLight {
            radiance: DVec3::ZERO,
            transmittance: DVec3::ONE,
        };
    };
    let present = Present::of(atm);
    let profiles = present.profiles();
    let Scratch {
        cuts: cut_list,
        extra,
        levels,
    } = scratch;
    sun_cuts(
        atm, profiles, scheme, origin, dir, sun, &span, levels, extra,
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
        extra,
        cut_list,
    );
    let c = dir.dot(sun);
    let (p_rayleigh, p_mie) = (phase::rayleigh(c), phase::mie(c, atm.mie_g));
    let rayleigh = atm.rayleigh * p_rayleigh;
    let mie = atm.mie_scattering * p_mie;
    let (sum, transmittance) = march(
        atm,
        rule(scheme.nodes),
        origin,
        dir,
        r,
        mu,
        cut_list,
        (Grade::Even, Grade::Even),
        |s| match sun_depth(s.position, s.radius) {
            Some(d) => (
                rayleigh * s.density[0] + DVec3::splat(mie * s.density[1]),
                d,
            ),
            None => (DVec3::ZERO, DVec3::ZERO),
        },
    );
    let mut radiance = sum * atm.sun_irradiance;
    if with_ground && span.ground {
        let point = origin + dir * span.end;
        let cos = point.normalize().dot(sun);
        if cos > 0.0 && atm.ground_albedo != DVec3::ZERO {
            if let Some(d) = sun_depth(point, g) {
                radiance +=
                    transmittance * atm.ground_albedo / PI * atm.sun_irradiance * exp_neg3(d) * cos;
            }
        }
    }
    RayLight {
        radiance,
        transmittance,
    }
}

/// The first order with the sun's transmittance integrated afresh at every node, the view ray
/// by [`FIRST_ORDER_SCHEME`] and the sun's by [`SUN_SCHEME`].
pub(super) fn first_order(
    atm: &Atmosphere,
    origin: DVec3,
    dir: DVec3,
    sun: DVec3,
    limit: f64,
    with_ground: bool,
) -> RayLight {
    first_order_with(
        atm,
        &FIRST_ORDER_SCHEME,
        &SUN_SCHEME,
        origin,
        dir,
        sun,
        limit,
        with_ground,
    )
}

/// The first order with the given schemes for the view ray and the sun's.
#[allow(clippy::too_many_arguments)]
pub(super) fn first_order_with(
    atm: &Atmosphere,
    view_scheme: &Scheme,
    sun_scheme: &Scheme,
    origin: DVec3,
    dir: DVec3,
    sun: DVec3,
    limit: f64,
    with_ground: bool,
) -> RayLight {
    let mut sun_scratch = Vec::new();
    let sun_depth = |p: DVec3, radius: f64| {
        let mu_s = (p.dot(sun) / p.length()).clamp(-1.0, 1.0);
        sun_depth_at(atm, sun_scheme, lift(atm, radius), mu_s, &mut sun_scratch)
    };
    single_scattering(
        atm,
        view_scheme,
        origin,
        dir,
        sun,
        limit,
        with_ground,
        sun_depth,
        &mut Scratch::default(),
    )
}
