//! Whole epipolar frames through the executor, for the closed-form and quadrature checks in
//! `closed_form_directional` and `closed_form_spot`: a 64 x 36 camera looking down -z at a
//! surface 20 units away, the medium, the imported depth, shadow map, table and glass, and
//! the error of a frame against the wanted inscattering.

use crate::harness::Harness;
use epigraph_graph::plan::TextureDesc;
use epigraph_graph::{load_and_compile, ParamSet};
use epigraph_passes_scatter::epipolar::uniforms::{EpipolarParams, MarchParams};
use epigraph_passes_scatter::epipolar::EpipolarConfig;
use epigraph_resources::{Executor, Gpu, GpuRequest};
use epigraph_scene::medium::{Medium, Phase};
use epigraph_scene::uniforms::{CameraUniform, LightUniform, MediumUniform};
use glam::{DVec3, Mat4, UVec4, Vec3, Vec4};
use std::path::Path;

pub(crate) const W: u32 = 64;
pub(crate) const H: u32 = 36;
pub(crate) const SHADOW: u32 = 64;
const NEAR: f32 = 0.1;
const FAR: f32 = 100.0;
/// Camera z of every pixel.
const SURFACE_Z: f32 = 20.0;

pub(crate) fn medium() -> Medium {
    Medium {
        rayleigh: DVec3::new(0.01, 0.02, 0.04),
        mie: 0.01,
        mie_absorption: 0.0,
        mie_phase: Phase::CornetteShanks(0.5),
    }
}

pub(crate) fn uniforms(direction: Vec3) -> (CameraUniform, LightUniform, MediumUniform) {
    let view = Mat4::look_to_rh(Vec3::ZERO, Vec3::NEG_Z, Vec3::Y);
    let proj = Mat4::perspective_rh(1.0, W as f32 / H as f32, NEAR, FAR);
    let view_proj = proj * view;
    let camera = CameraUniform {
        view,
        proj,
        view_proj,
        inv_view_proj: view_proj.inverse(),
        position: Vec4::new(0.0, 0.0, 0.0, 1.0),
        forward: Vec4::new(0.0, 0.0, -1.0, 0.0),
        clip: Vec4::new(NEAR, FAR, 0.5f32.tan(), W as f32 / H as f32),
        screen: Vec4::new(W as f32, H as f32, 1.0 / W as f32, 1.0 / H as f32),
    };
    let light_view = Mat4::look_to_rh(-direction * 50.0, direction, Vec3::Z);
    let light_proj = Mat4::orthographic_rh(-60.0, 60.0, -60.0, 60.0, 0.0, 100.0);
    let light = LightUniform {
        view_proj: light_proj * light_view,
        view: light_view,
        inv_view_proj: (light_proj * light_view).inverse(),
        position: (-direction * 50.0).extend(0.0),
        direction: direction.extend(-1.0),
        radiance: Vec4::new(1.0, 1.0, 1.0, SHADOW as f32),
        params: Vec4::new(0.0, 100.0, 1.0 / SHADOW as f32, FAR),
        kind: UVec4::new(2, 0, 0, 0),
        frustum: Vec4::new(60.0, 0.0, 0.0, 0.0),
    };
    let m = medium();
    let medium = MediumUniform {
        rayleigh: m.rayleigh.as_vec3().extend(0.0),
        mie: Vec4::new(m.mie as f32, 0.0, 0.5, 0.0),
        extinction: m.extinction().as_vec3().extend(0.0),
        phase: UVec4::new(2, 0, 0, 0),
    };
    (camera, light, medium)
}

fn texture(gpu: &Gpu, format: wgpu::TextureFormat, width: u32, height: u32) -> wgpu::Texture {
    let desc = TextureDesc {
        format,
        dimension: wgpu::TextureDimension::D2,
        size: [width, height, 1],
        mip_level_count: 1,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
    };
    gpu.device
        .create_texture(&epigraph_resources::texture_descriptor(&desc, "import"))
}

/// Direction the sun shines in, for the directional frames.
pub(crate) const DIRECTION: Vec3 = Vec3::new(0.3, -0.4, -0.8);

/// Writes a whole texture from tightly packed rows.
fn fill(gpu: &Gpu, texture: &wgpu::Texture, bytes: &[u8], texel_bytes: u32) {
    gpu.queue.write_texture(
        texture.as_image_copy(),
        bytes,
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(texture.width() * texel_bytes),
            rows_per_image: None,
        },
        texture.size(),
    );
}

/// What differs between the frames of these tests.
pub(crate) struct Setup {
    pub(crate) use_trees: bool,
    /// Samples between initial ray-marching samples.
    pub(crate) initial_step: u32,
    pub(crate) light: LightUniform,
    pub(crate) shadow_depths: Vec<f32>,
    /// The point-light table (RGBA per texel, TABLE x TABLE) for point and spot lights.
    pub(crate) table: Option<Vec<f32>>,
    /// A uniform stained-glass colour (RGBA8) for the coloured variants.
    pub(crate) glass: Option<[u8; 4]>,
    /// A pixel column nearer than the rest (at camera z = THIN_Z): thinner than the
    /// sampling, so unwarp finds no neighbour of its depth and the fix-up pass takes it.
    pub(crate) thin_column: Option<u32>,
}

/// Camera z of the thin column.
const THIN_Z: f32 = 5.0;

/// Camera z of pixel (x, y) in a frame.
pub(crate) fn surface_z(x: u32, thin_column: Option<u32>) -> f32 {
    if thin_column == Some(x) {
        THIN_Z
    } else {
        SURFACE_Z
    }
}

/// Table texels per side for the spot-light frame.
pub(crate) const TABLE: u32 = 256;

/// Renders one frame and returns `scattered` (RGBA per pixel).
pub(crate) fn render_with(setup: &Setup) -> Vec<f32> {
    let point = setup.table.is_some();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let params = ParamSet::default()
        .with("screen.w", W as f64)
        .with("screen.h", H as f64)
        .with("slices", 64.0)
        .with("samples", 64.0)
        .with("shadow.size", SHADOW as f64)
        .with("max_step", 8.0)
        .with("point_light", point as u32 as f64)
        .with("spot_light", point as u32 as f64)
        .with("table.size", TABLE as f64)
        .with("use_trees", setup.use_trees as u32 as f64)
        .with("initial_step", setup.initial_step as f64)
        .with("colored_shafts", setup.glass.is_some() as u32 as f64);
    let plan = load_and_compile(&root.join("graphs/epipolar.ron"), &params)
        .unwrap_or_else(|e| panic!("{e}"));
    let gpu = Gpu::new(&GpuRequest {
        features: plan.features,
        no_timestamps: true,
        ..Default::default()
    })
    .unwrap_or_else(|e| panic!("this GPU test needs a wgpu adapter: {e}"));
    let mut exec =
        Executor::new(&gpu, &plan, &root.join("shaders")).unwrap_or_else(|e| panic!("{e}"));
    let harness = Harness::with_gpu(gpu.clone());
    // Depth of camera z under the [0, 1] perspective: d = (far - near far / z) / (far - near).
    let depths: Vec<f32> = (0..W * H)
        .map(|i| (FAR - NEAR * FAR / surface_z(i % W, setup.thin_column)) / (FAR - NEAR))
        .collect();
    let depth = harness.depth_texture(W, H, &depths);
    let shadow = harness.depth_texture(SHADOW, SHADOW, &setup.shadow_depths);
    exec.import_texture("camera_depth", depth).unwrap();
    exec.import_texture("shadow_map", shadow).unwrap();
    let radiance = texture(&gpu, wgpu::TextureFormat::Rgba16Float, W, H);
    exec.import_texture("scene_radiance", radiance).unwrap();
    let glass = texture(&gpu, wgpu::TextureFormat::Rgba8Unorm, SHADOW, SHADOW);
    if let Some(color) = setup.glass {
        let texels: Vec<u8> = (0..SHADOW * SHADOW).flat_map(|_| color).collect();
        fill(&gpu, &glass, &texels, 4);
    }
    exec.import_texture("light_color", glass).unwrap();
    if let Some(table) = &setup.table {
        let texture = texture(&gpu, wgpu::TextureFormat::Rgba32Float, TABLE, TABLE);
        fill(&gpu, &texture, bytemuck::cast_slice(table), 16);
        exec.import_texture("point_light_table", texture).unwrap();
    }
    let (camera, _, medium_block) = uniforms(DIRECTION.normalize());
    let light = setup.light;
    let config = EpipolarConfig {
        width: W,
        height: H,
        slices: 64,
        samples: 64,
        initial_step: setup.initial_step,
        epipole_density: 4,
        refine_threshold: 0.05,
        inscatter_threshold: 0.03,
    };
    let march = MarchParams {
        min_max_resolution: SHADOW,
        max_step: 8,
        fixup_steps: 16,
        bilateral_threshold: 0.05,
        fixup_min_weight: 1e-3,
        max_distance: FAR,
    };
    exec.set_uniform("camera", &camera).unwrap();
    exec.set_uniform("light", &light).unwrap();
    exec.set_uniform("medium", &medium_block).unwrap();
    exec.set_uniform("epipolar", &EpipolarParams::new(&config, &march))
        .unwrap();
    exec.run_frame().unwrap_or_else(|e| panic!("{e}"));
    let out = exec.read_f32("scattered").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(out.channels, 4);
    out.data
}

/// A directional-light frame.
pub(crate) fn render(use_trees: bool, shadow_depths: &[f32]) -> Vec<f32> {
    render_with(&Setup {
        use_trees,
        initial_step: 16,
        light: uniforms(DIRECTION.normalize()).1,
        shadow_depths: shadow_depths.to_vec(),
        table: None,
        glass: None,
        thin_column: None,
    })
}

/// The view direction of pixel (x, y) and the length of its ray to the z = 20 plane.
pub(crate) fn pixel_ray(x: u32, y: u32) -> (DVec3, f64) {
    pixel_ray_to(x, y, SURFACE_Z)
}

/// The same to a surface at camera z `z`.
pub(crate) fn pixel_ray_to(x: u32, y: u32, z: f32) -> (DVec3, f64) {
    let (camera, _, _) = uniforms(DIRECTION.normalize());
    let ndc = glam::DVec2::new(
        (x as f64 + 0.5) / W as f64 * 2.0 - 1.0,
        1.0 - (y as f64 + 0.5) / H as f64 * 2.0,
    );
    let p = camera.inv_view_proj.as_dmat4() * glam::DVec4::new(ndc.x, ndc.y, 0.5, 1.0);
    let v = (p.truncate() / p.w).normalize();
    (v, z as f64 / -v.z)
}

/// Largest error of a frame against `want`, relative to the largest wanted value.
pub(crate) fn frame_error(frame: &[f32], want: impl Fn(u32, u32) -> DVec3) -> f64 {
    let (mut worst, mut peak) = (0.0f64, 0.0f64);
    for y in 0..H {
        for x in 0..W {
            let w = want(x, y);
            let got = &frame[((y * W + x) * 4) as usize..];
            for c in 0..3 {
                worst = worst.max((got[c] as f64 - w[c]).abs());
                peak = peak.max(w[c]);
            }
        }
    }
    worst / peak
}
