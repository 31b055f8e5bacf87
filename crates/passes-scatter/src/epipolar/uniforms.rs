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
    /// Min/max resolution R, maximum step, 0, 0.
    pub tree: [u32; 4],
    /// Refine threshold, bilateral depth threshold T, fix-up minimum weight, 0.
    pub thresholds: [f32; 4],
}

impl EpipolarParams {
    /// The block for a sampling configuration and min/max tree sizes.
    pub fn new(
        config: &EpipolarConfig,
        min_max_resolution: u32,
        max_step: u32,
        bilateral_threshold: f32,
        fixup_min_weight: f32,
    ) -> Self {
        EpipolarParams {
            counts: [
                config.slices,
                config.samples,
                config.initial_step,
                config.epipole_density,
            ],
            tree: [min_max_resolution, max_step, 0, 0],
            thresholds: [
                config.refine_threshold,
                bilateral_threshold,
                fixup_min_weight,
                0.0,
            ],
        }
    }
}
