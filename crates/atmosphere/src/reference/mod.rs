//! An independent f64 quadrature of the atmosphere: optical lengths, transmittances, and the
//! sky's radiance to one or two scattering events, for testing the GPU tables against.
//!
//! Planet space has the planet's centre at the origin, in metres. Every integral is a composite
//! Gauss-Legendre rule on segments cut where the densities change (graded to each exponential
//! profile's scale height from the ray's lowest point, at the tent's kinks, at the tangent
//! point, at the edges of the planet's shadow); nothing here is shared with the tables.

mod dome;
mod grading;
mod march;
mod optical;
mod phase;
mod quadrature;
mod radiance;
mod ray;
mod second_order;
mod single;
mod sphere;
mod sun_table;
#[cfg(test)]
mod tests;

pub use dome::dome_direction;
pub use optical::{optical_length, sun_transmittance, transmittance, transmittance_between};
pub use radiance::{aerial_perspective, sky_radiance};
