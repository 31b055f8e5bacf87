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
/// the second order; ground reflection of the direct sun counts as one event, Lambertian with
/// atm.ground_albedo). Integrates to the top of the atmosphere or the ground. Does not include
/// the sun's disc itself. `orders` must be 1 or 2 (panic otherwise is acceptable, document it).
///
/// Panics unless `orders` is 1 or 2. A ground reflection counts as an event whatever it
/// reflects, so the second order is: twice scattered in the air; reflected by the ground then
/// scattered; and, where the view meets the ground, scattered then reflected there.
///
/// Order 1 integrates T(eye, x) (beta_R(x) p_R + beta_M(x) p_M) E T_sun(x) along the view ray
/// with composite 8-point Gauss-Legendre quadrature: segments one scale height apart near the
/// ray's lowest point (growing farther up), at the tent's kinks, the tangent point and the
/// edges of the planet's shadow, split to at most 0.5 optical depth; the transmittance from
/// the eye to each node by the rule's cumulative matrix, the sun's by its own quadrature.
/// Order 2 integrates, at 4-point nodes along the view ray, the single-scattered radiance
/// from every direction (a product rule over the polar angle about the local up, cut at the
/// horizon, and the azimuth, both graded about the sun's and the view's Mie peaks) times the
/// phase functions; each of those rays is integrated like the first order with coarser
/// segments and the sun's transmittance from a table built once per atmosphere. A position
/// below the ground is taken onto it; from above the top the ray is integrated from where it
/// enters.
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
/// Panics unless `orders` is 1 or 2. Integrates like [`sky_radiance`] over the part of the
/// first `distance` metres inside the atmosphere (stopping early at the ground or the top), with
/// no ground reflection: the surface stands where the ray stops.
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
