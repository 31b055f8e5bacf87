//! The public radiances: the sky seen along a ray, and the aerial perspective of a surface, to one or two scattering events.

use super::second_order::{second_order, Counts};
use super::single::first_order;
use crate::planet::Atmosphere;
use glam::DVec3;

/// The position taken onto the ground where it lies below it.
fn lift_point(atm: &Atmosphere, position: DVec3) -> DVec3 {
    let r = position.length();
    if r < atm.ground_radius {
        position * (atm.ground_radius / r)
    } else {
        position
    }
}

fn check_orders(orders: u32) {
    assert!(
        orders == 1 || orders == 2,
        "the reference counts 1 or 2 scattering events, not {orders}"
    );
}

/// Radiance seen from `position` looking along unit `view` with the sun towards unit `sun`,
/// counting light paths of at most `orders` scattering events (1: single scattering; 2: plus
/// the second order). A reflection by the ground counts as an event, Lambertian with
/// `atm.ground_albedo`. Integrates to the top of the atmosphere or the ground; does not
/// include the sun's disc itself.
///
/// # Panics
///
/// Unless `orders` is 1 or 2.
///
/// # Paths
///
/// Order 1: sunlight scattered once in the air, and the direct sun reflected by the ground
/// where the view meets it. Order 2 adds: scattered twice in the air; reflected by the ground,
/// then scattered; and, where the view meets the ground, scattered then reflected there.
///
/// # Quadrature
///
/// Order 1 integrates T(eye, x) (beta_R(x) p_R + beta_M(x) p_M) E T_sun(x) along the view
/// ray with composite 8-point Gauss-Legendre quadrature on segments two scale heights apart
/// near the ray's lowest point (growing farther up), cut at the tent's kinks, the tangent
/// point, the edges of the planet's shadow and where the rays towards the sun graze graded
/// heights, and split to at most one optical depth; the transmittance from the eye to each
/// node comes from the rule's cumulative matrix, the sun's from its own quadrature along the
/// ray towards the sun (about 0.2 ms a ray in release, within 1e-7 of much finer rules).
///
/// Order 2 integrates, along the view ray, the single-scattered light arriving from every
/// direction times the phase functions towards the eye: found at 3 nodes of each segment and
/// interpolated to the 8 that integrate it against the scattering coefficients and the
/// transmittance. Over directions it is a product rule about the local up: Gauss-Legendre in
/// the polar angle, cut at the horizon, geometrically towards it from both sides and at the
/// limb, and in azimuth, both graded about the sun's and the view's Mie peaks. Each of those
/// rays is integrated like the first order with coarser segments, the sun's transmittance
/// interpolated from a table of f64 quadratures built once per atmosphere (about 40 ms a ray
/// in release, within about 0.4% of much finer counts).
///
/// A position below the ground is taken onto it; from above the top the ray is integrated
/// from where it enters.
pub fn sky_radiance(
    atm: &Atmosphere,
    position: DVec3,
    view: DVec3,
    sun: DVec3,
    orders: u32,
) -> DVec3 {
    check_orders(orders);
    let p = lift_point(atm, position);
    let first = first_order(atm, p, view, sun, f64::INFINITY, true).radiance;
    if orders == 1 {
        first
    } else {
        first + second_order(atm, p, view, sun, f64::INFINITY, true, &Counts::STANDARD)
    }
}

/// Inscattered radiance and transmittance along the first `distance` metres of the ray
/// (aerial perspective of a surface at that distance), same orders rule.
///
/// # Panics
///
/// Unless `orders` is 1 or 2.
///
/// Integrates like [`sky_radiance`] over the part of the first `distance` metres inside the
/// atmosphere (stopping early at the ground or the top), without the reflection where the ray
/// stops: the surface stands there. The second order still counts light reflected by the
/// ground elsewhere and then scattered into the ray. The transmittance is over the same part.
pub fn aerial_perspective(
    atm: &Atmosphere,
    position: DVec3,
    view: DVec3,
    distance: f64,
    sun: DVec3,
    orders: u32,
) -> (DVec3, DVec3) {
    check_orders(orders);
    let p = lift_point(atm, position);
    let first = first_order(atm, p, view, sun, distance, false);
    let mut inscatter = first.radiance;
    if orders == 2 {
        inscatter += second_order(atm, p, view, sun, distance, false, &Counts::STANDARD);
    }
    (inscatter, first.transmittance)
}
