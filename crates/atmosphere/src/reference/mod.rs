//! An independent f64 quadrature of the atmosphere: optical lengths, transmittances, and the
//! sky's radiance to one or two scattering events, for testing the GPU tables against.
//!
//! Planet space has the planet's centre at the origin, in metres. Every integral is a composite
//! Gauss-Legendre rule on segments cut where the densities change (graded to each exponential
//! profile's scale height from the ray's lowest point, at the tent's kinks, at the tangent
//! point, at the edges of the planet's shadow); nothing here is shared with the tables.
//!
//! The phase functions are Rayleigh's, 3 / (16 pi) (1 + c^2), and Cornette-Shanks' for Mie,
//! of the cosine c between the view direction and the direction towards the light. The sun is
//! a directional source of irradiance `sun_irradiance` at the top of the atmosphere; a point
//! whose ray towards the sun meets the ground is in the planet's shadow. Radiances come in the
//! units of `sun_irradiance` per steradian.

mod arriving;
mod dome;
mod exp;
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
