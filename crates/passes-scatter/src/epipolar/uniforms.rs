//! The `epipolar` uniform block (WGSL `EpipolarParams` in `shaders/epipolar/common.wgsl`).

use super::EpipolarConfig;
use bytemuck::{Pod, Zeroable};

/// Sampling parameters every epipolar kernel reads; the scene's `camera` and `light` blocks
/// carry the rest.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct EpipolarParams {
    /// Slices S, samples per slice N, initial step, epipole density factor.
    pub counts: [u32; 4],
    /// Min/max resolution R, maximum step, fix-up steps, 0.
    pub tree: [u32; 4],
    /// Relative refine threshold, relative bilateral threshold, fix-up minimum weight,
    /// relative inscattering threshold.
    pub thresholds: [f32; 4],
    /// Maximum tracing distance, 0, 0, 0 (the point-light table's range is the scene's
    /// `Light.params.w`).
    pub ranges: [f32; 4],
}

/// The tree, filter and range parameters of [`EpipolarParams`] besides the sampling ones.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarchParams {
    /// Min/max resolution R.
    pub min_max_resolution: u32,
    /// Largest tree step.
    pub max_step: u32,
    /// Steps of the fix-up march.
    pub fixup_steps: u32,
    /// Relative depth threshold t of the bilateral weight (T / max(|dz|, T))^4, T = t z at a
    /// pixel of camera z.
    pub bilateral_threshold: f32,
    /// Total bilateral weight below which a pixel is fixed up.
    pub fixup_min_weight: f32,
    /// Maximum tracing distance.
    pub max_distance: f32,
}

impl EpipolarParams {
    /// The block for a sampling configuration and the march parameters.
    pub fn new(config: &EpipolarConfig, march: &MarchParams) -> Self {
        EpipolarParams {
            counts: [
                config.slices,
                config.samples,
                config.initial_step,
                config.epipole_density,
            ],
            tree: [
                march.min_max_resolution,
                march.max_step,
                march.fixup_steps,
                0,
            ],
            thresholds: [
                config.refine_threshold,
                march.bilateral_threshold,
                march.fixup_min_weight,
                config.inscatter_threshold,
            ],
            ranges: [march.max_distance, 0.0, 0.0, 0.0],
        }
    }
}
