//! A camera, a light and sampling parameters, as uniform bytes for the kernels and as the
//! inputs of the CPU rules.

use crate::harness::{Bind, Kernel};
use epigraph_passes_scatter::epipolar::end_points::light_screen_position;
use epigraph_passes_scatter::epipolar::slice_uv::{ShadowLight, SliceUvInputs};
use epigraph_passes_scatter::epipolar::uniforms::{EpipolarParams, MarchParams};
use epigraph_passes_scatter::epipolar::EpipolarConfig;
use glam::{Mat4, Vec2, Vec3, Vec4};

/// `LIGHT_SPOT` in scene_types.wgsl.
pub const LIGHT_SPOT: u32 = 1;
/// `LIGHT_DIRECTIONAL` in scene_types.wgsl.
pub const LIGHT_DIRECTIONAL: u32 = 2;

/// What a frame's uniform blocks hold.
#[derive(Debug, Clone, Copy)]
pub struct Frame {
    pub config: EpipolarConfig,
    pub camera_view_proj: Mat4,
    pub camera_position: Vec3,
    pub light_kind: u32,
    pub light_view_proj: Mat4,
    /// xyz position, w = 1 positional, 0 directional.
    pub light_position: Vec4,
    /// xyz unit axis, w = cos(half-angle).
    pub light_direction: Vec4,
    pub shadow_size: u32,
    pub tree: [u32; 2],
}

impl Frame {
    /// A frame whose camera clip space is given directly (identity view-proj by default).
    pub fn screen_space(config: EpipolarConfig, light_position: Vec4) -> Frame {
        Frame {
            config,
            camera_view_proj: Mat4::IDENTITY,
            camera_position: Vec3::ZERO,
            light_kind: LIGHT_SPOT,
            light_view_proj: Mat4::IDENTITY,
            light_position,
            light_direction: Vec4::new(0.0, 0.0, -1.0, 0.5),
            shadow_size: 512,
            tree: [64, 16],
        }
    }

    /// The light in camera clip space, as `light_clip()` in common.wgsl computes it.
    pub fn light_clip(&self) -> Vec4 {
        if self.light_position.w == 0.0 {
            self.camera_view_proj * (-self.light_direction.truncate()).extend(0.0)
        } else {
            self.camera_view_proj * self.light_position.truncate().extend(1.0)
        }
    }

    /// The epipole.
    pub fn light_ndc(&self) -> Vec2 {
        light_screen_position(self.light_clip())
    }

    /// The `epipolar`, `camera` and `light` blocks, those the kernel uses.
    pub fn uniforms(&self, kernel: &Kernel, names: &[&'static str]) -> Vec<(&'static str, Bind)> {
        let c = &self.config;
        let march = MarchParams {
            min_max_resolution: self.tree[0],
            max_step: self.tree[1],
            fixup_steps: 16,
            bilateral_threshold: 0.05,
            fixup_min_weight: 1e-3,
            max_distance: 100.0,
        };
        let params = EpipolarParams::new(c, &march);
        let (w, h) = (c.width as f32, c.height as f32);
        let mut out = Vec::new();
        for name in names {
            let bind = match *name {
                "epipolar" => Bind::Uniform(bytemuck::bytes_of(&params).to_vec()),
                "camera" => kernel
                    .uniform("Camera")
                    .f32s("view_proj", &self.camera_view_proj.to_cols_array())
                    .f32s(
                        "inv_view_proj",
                        &self.camera_view_proj.inverse().to_cols_array(),
                    )
                    .f32s("position", &self.camera_position.extend(1.0).to_array())
                    .f32s("screen", &[w, h, 1.0 / w, 1.0 / h])
                    .bind(),
                "light" => kernel
                    .uniform("Light")
                    .f32s("view_proj", &self.light_view_proj.to_cols_array())
                    .f32s("position", &self.light_position.to_array())
                    .f32s("direction", &self.light_direction.to_array())
                    .f32s("radiance", &[1.0, 1.0, 1.0, self.shadow_size as f32])
                    .u32s("kind", &[self.light_kind, 0, 0, 0])
                    .bind(),
                other => panic!("no uniform block {other}"),
            };
            out.push((*name, bind));
        }
        out
    }

    /// The slice-UV rule's inputs in f64, from the same f32 values the kernel reads.
    pub fn slice_uv_inputs(&self) -> SliceUvInputs {
        let axis = self.light_direction.truncate().as_dvec3();
        SliceUvInputs {
            camera_position: self.camera_position.as_dvec3(),
            camera_inv_view_proj: self.camera_view_proj.inverse().as_dmat4(),
            light_view_proj: self.light_view_proj.as_dmat4(),
            light: if self.light_kind == LIGHT_DIRECTIONAL {
                ShadowLight::Directional { direction: axis }
            } else {
                ShadowLight::Spot {
                    position: self.light_position.truncate().as_dvec3(),
                    axis,
                    cos_half_angle: self.light_direction.w as f64,
                }
            },
            shadow_size: self.shadow_size,
        }
    }
}

/// A small deterministic generator for test inputs.
pub struct Rng(u64);

impl Rng {
    /// Seeded.
    pub fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    /// Uniform in [0, 1).
    pub fn next(&mut self) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
}
