//! The light-scattering technique: medium and light math in f64 (the CPU reference), the
//! point-light table, the reference integrators the GPU passes are checked against, and the
//! epipolar kernels' per-stage rules stated on the CPU. No GPU here: the host that runs the
//! passes is `epigraph-frame`.

pub mod directional;
pub mod epipolar;
pub mod phase;
pub mod point;
pub mod quadrature;
pub mod reference;
pub mod table;
