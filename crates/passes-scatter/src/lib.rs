//! The light-scattering technique: medium and light math in f64 (the CPU reference), the
//! point-light table, and the reference integrators the GPU passes are checked against.

pub mod debug_views;
pub mod directional;
pub mod epipolar;
pub mod frame;
pub mod phase;
pub mod point;
pub mod quadrature;
pub mod reference;
pub mod scene_inputs;
pub mod stability;
pub mod table;
