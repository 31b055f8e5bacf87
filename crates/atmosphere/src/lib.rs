//! A planet's atmosphere for epigraph: its parameters ([`Atmosphere`]), the GPU block the
//! tables and sky passes read ([`AtmosphereUniform`], [`SunUniform`]), and an independent f64 quadrature of
//! what those tables approximate ([`reference`]).

mod gpu;
mod planet;
pub mod reference;

pub use gpu::{AtmosphereUniform, Sampling, SunUniform};
pub use planet::{Atmosphere, Profile};
