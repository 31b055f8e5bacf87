//! The epipolar pipeline's rules, stated plainly on the CPU: each stage's WGSL kernel in
//! `shaders/epipolar/` is checked against the function here that states the same rule.
//!
//! Conventions shared with the kernels: NDC has y up, texture row 0 is the top of the screen;
//! invalid slices and samples carry the sentinels [`INVALID_NDC`] and [`INVALID_Z`].

pub mod cone;
pub mod config;
pub mod coordinates;
pub mod end_points;
pub mod error;
pub mod f16_bounds;
pub mod interpolate;
pub mod min_max_tree;
pub mod refine;
pub mod slice_uv;
pub mod traversal;
pub mod uniforms;
pub mod unwarp;
pub mod work_list;

pub use config::EpipolarConfig;
pub use error::EpipolarError;

/// Coordinate written for invalid slices and samples: far outside any screen or rescaled line.
pub const INVALID_NDC: f32 = -1.0e4;

/// Epipolar camera z of an invalid sample: so far from any real depth that the bilateral
/// weight (T / |dz|)^4 underflows to zero.
pub const INVALID_Z: f32 = -1.0e30;

/// A projected light farther than this (in NDC) is pulled in to this length along its
/// direction, so that near w = 0 the epipole stays finite.
pub const MAX_LIGHT_NDC: f32 = 100.0;

/// Shortest on-screen slice, in pixels, that is kept; shorter ones only touch the border.
pub const MIN_SLICE_PIXELS: f32 = 1.0e-3;
