//! Optical lengths and transmittances: composite Gauss-Legendre quadrature of the densities along straight rays.

use super::exp::exp_neg;
use super::grading::{cuts, Present, Scheme};
use super::quadrature::{for_each_node, rule};
use super::ray::{height_at, hits_ground, shell_span, Span};
use crate::planet::{Atmosphere, Profile};
use glam::DVec3;

/// The cuts and nodes of the first order's rays towards the sun and of the second order's
/// sun table: segments of three scale heights, growing to 0.35 of their height above the
/// ray's lowest point farther up, 6 nodes each.
pub(super) const SUN_SCHEME: Scheme = Scheme {
    step: 3.0,
    growth: 0.35,
    max_depth: f64::INFINITY,
    nodes: 6,
    ground_levels: 0,
};

/// The cuts and nodes of the public optical lengths and transmittances, finer than
/// [`SUN_SCHEME`] since they are called one at a time: segments of 1.5 scale heights, growing
/// to a fifth of their height above the ray's lowest point farther up, 10 nodes each.
const PUBLIC_SCHEME: Scheme = Scheme {
    step: 1.5,
    growth: 0.2,
    max_depth: f64::INFINITY,
    nodes: 10,
    ground_levels: 0,
};

/// A profile's density at height `h`: [`Profile::density`], with the inlined exponential.
#[inline(always)]
fn density(profile: Profile, h: f64) -> f64 {
    match profile {
        // The reciprocal is loop-invariant where the division would not be.
        Profile::Exponential { scale_height } => exp_neg(-h * (1.0 / scale_height)),
        other => other.density(h),
    }
}

/// The density factors (Rayleigh, Mie, ozone) at height `h`.
#[inline(always)]
pub(super) fn densities(atm: &Atmosphere, h: f64) -> [f64; 3] {
    [
        density(atm.rayleigh_profile, h),
        density(atm.mie_profile, h),
        density(atm.ozone_profile, h),
    ]
}

/// Extinction per metre from the density factors: what [`Atmosphere::extinction`] gives.
#[inline]
pub(super) fn extinction(atm: &Atmosphere, d: [f64; 3]) -> DVec3 {
    atm.rayleigh * d[0] + DVec3::splat(atm.mie_extinction * d[1]) + atm.ozone * d[2]
}

/// Optical depth from the optical lengths (Rayleigh, Mie, ozone).
#[inline]
pub(super) fn depth(atm: &Atmosphere, lengths: [f64; 3]) -> DVec3 {
    atm.rayleigh * lengths[0]
        + DVec3::splat(atm.mie_extinction * lengths[1])
        + atm.ozone * lengths[2]
}

/// A radius not below the ground: positions under it are taken onto it.
#[inline]
pub(super) fn lift(atm: &Atmosphere, r: f64) -> f64 {
    r.max(atm.ground_radius)
}

/// The optical lengths (Rayleigh, Mie, ozone density integrated over metres) of `span` of the
/// ray from radius `r` with cosine `mu`, by `scheme`'s composite Gauss-Legendre rule.
pub(super) fn optical_lengths(
    atm: &Atmosphere,
    scheme: &Scheme,
    r: f64,
    mu: f64,
    span: &Span,
    scratch: &mut Vec<f64>,
) -> [f64; 3] {
    let present = Present::of(atm);
    let (g, t) = (atm.ground_radius, atm.top_radius);
    cuts(
        g,
        t,
        present.profiles(),
        None,
        scheme,
        r,
        mu,
        span,
        &[],
        scratch,
    );
    let mut sum = [0.0; 3];
    for_each_node(scratch, rule(scheme.nodes), |x, w| {
        let d = densities(atm, height_at(r, mu, x, g));
        for (s, d) in sum.iter_mut().zip(d) {
            *s += w * d;
        }
    });
    sum
}

/// Optical depth towards the sun from radius `r` with the sun's cosine `mu_s` to the top,
/// `None` where the ray meets the ground.
pub(super) fn sun_depth_at(
    atm: &Atmosphere,
    scheme: &Scheme,
    r: f64,
    mu_s: f64,
    scratch: &mut Vec<f64>,
) -> Option<DVec3> {
    if hits_ground(r, mu_s, atm.ground_radius) {
        return None;
    }
    Some(
        match shell_span(atm.ground_radius, atm.top_radius, r, mu_s, f64::INFINITY) {
            Some(span) => depth(atm, optical_lengths(atm, scheme, r, mu_s, &span, scratch)),
            None => DVec3::ZERO,
        },
    )
}

/// Density-weighted length (metres) of `profile` from radius r along a ray whose direction
/// has cosine mu with the local up, to where it leaves the atmosphere or meets the ground.
///
/// Integrates `profile.density(h)` over the ray's length inside the shell between the ground
/// and the top with composite 10-point Gauss-Legendre quadrature, the segments cut at
/// heights 1.5 scale heights apart near the ray's lowest point (growing to a fifth of the
/// height above it farther up), at the tent's kinks and at the tangent point. A radius below the
/// ground is taken as the ground; from above the top the ray is integrated from where it
/// enters.
pub fn optical_length(atm: &Atmosphere, profile: Profile, r: f64, mu: f64) -> f64 {
    let r = lift(atm, r);
    let (g, t) = (atm.ground_radius, atm.top_radius);
    let Some(span) = shell_span(g, t, r, mu, f64::INFINITY) else {
        return 0.0;
    };
    let mut out = Vec::new();
    cuts(
        g,
        t,
        &[profile],
        None,
        &PUBLIC_SCHEME,
        r,
        mu,
        &span,
        &[],
        &mut out,
    );
    let mut sum = 0.0;
    for_each_node(&out, rule(PUBLIC_SCHEME.nodes), |x, w| {
        sum += w * profile.density(height_at(r, mu, x, g));
    });
    sum
}

/// Transmittance from (r, mu) to the top of the atmosphere or the ground (all constituents:
/// Rayleigh, Mie extinction, ozone).
///
/// e^(-tau) with tau the Rayleigh, Mie-extinction and ozone coefficients times their optical
/// lengths, integrated together as in [`optical_length`].
pub fn transmittance(atm: &Atmosphere, r: f64, mu: f64) -> DVec3 {
    let r = lift(atm, r);
    match shell_span(atm.ground_radius, atm.top_radius, r, mu, f64::INFINITY) {
        Some(span) => (-depth(
            atm,
            optical_lengths(atm, &PUBLIC_SCHEME, r, mu, &span, &mut Vec::new()),
        ))
        .exp(),
        None => DVec3::ONE,
    }
}

/// Transmittance along the straight segment between two planet-space points (both inside the
/// atmosphere).
///
/// The optical depth of the part of the segment inside the top sphere, integrated as in
/// [`transmittance`]; zero where the segment passes through the ground (a segment ending on
/// the ground is not blocked by it).
pub fn transmittance_between(atm: &Atmosphere, from: DVec3, to: DVec3) -> DVec3 {
    let delta = to - from;
    let d = delta.length();
    if d == 0.0 {
        return DVec3::ONE;
    }
    let dir = delta / d;
    let r = lift(atm, from.length());
    let mu = (from.dot(dir) / from.length()).clamp(-1.0, 1.0);
    // A segment ending on the ground (to rounding) reaches it; one going on beneath is cut.
    let blocked_before = d * (1.0 - 1e-9) - 1e-6;
    match shell_span(atm.ground_radius, atm.top_radius, r, mu, d) {
        Some(span) if span.ground && span.end < blocked_before => DVec3::ZERO,
        Some(span) => (-depth(
            atm,
            optical_lengths(atm, &PUBLIC_SCHEME, r, mu, &span, &mut Vec::new()),
        ))
        .exp(),
        None => DVec3::ONE,
    }
}

/// Transmittance from `position` towards the sun (unit `sun`), zero where the planet blocks
/// it.
///
/// [`transmittance`] at the position's radius and the sun's cosine with its up, or zero where
/// the ray towards the sun meets the ground.
pub fn sun_transmittance(atm: &Atmosphere, position: DVec3, sun: DVec3) -> DVec3 {
    let r = position.length();
    let mu_s = (position.dot(sun) / r).clamp(-1.0, 1.0);
    sun_depth_at(atm, &PUBLIC_SCHEME, lift(atm, r), mu_s, &mut Vec::new())
        .map_or(DVec3::ZERO, |d| (-d).exp())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fused_densities_match_the_atmospheres_own_coefficients() {
        for atm in [Atmosphere::earth(), Atmosphere::synthetic()] {
            for h in [0.0, 500.0, 12_000.0, 25_000.0, 33_000.0, 99_000.0] {
                let d = densities(&atm, h);
                let close =
                    |a: DVec3, b: DVec3| ((a - b).abs().max_element()) <= 1e-13 * b.max_element();
                assert!(close(extinction(&atm, d), atm.extinction(h)));
                let (rayleigh, mie) = atm.scattering(h);
                assert!(close(atm.rayleigh * d[0], rayleigh));
                assert!(((atm.mie_scattering * d[1]) - mie).abs() <= 1e-13 * mie);
            }
        }
    }
}
