//! The example's core, shared with its test: the procedural input, the compiled plan and one
//! frame on the GPU.

use epigraph_graph::plan::Plan;
use epigraph_graph::{load_and_compile, ParamSet};
use epigraph_resources::{Executor, FrameStats, Gpu};
use std::error::Error;
use std::path::PathBuf;

/// Every failure of the example as a value whose message says what went wrong.
pub type Result<T> = std::result::Result<T, Box<dyn Error>>;

/// The `settings` uniform block of `settings.wgsl`: the same fields in the same order.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Settings {
    /// Light above this value (per channel) feeds the bloom.
    pub threshold: f32,
    /// How much of the blurred excess is added back.
    pub strength: f32,
    /// Scale applied before the Reinhard curve.
    pub exposure: f32,
    /// Pads the block to the 16 bytes WGSL gives it.
    pub pad: f32,
}

impl Settings {
    /// The values the example renders with.
    pub const DEFAULT: Settings = Settings {
        threshold: 1.0,
        strength: 0.6,
        exposure: 1.0,
        pad: 0.0,
    };
}

/// A plan realised on the device after one frame, with what that frame cost.
pub struct Rendered {
    /// The executor, holding the frame's textures for readback.
    pub executor: Executor,
    /// Per-pass GPU and CPU times of the frame.
    pub stats: FrameStats,
}

/// The folder holding the graph and its shaders, wherever the example is run from.
pub fn example_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples/custom_graph")
}

/// Compiles `bloom.ron` with these parameter overrides (`width`, `height`, `radius`).
pub fn compile(params: &ParamSet) -> Result<Plan> {
    Ok(load_and_compile(&example_dir().join("bloom.ron"), params)?)
}

/// Bright lamps as (centre in image heights, radius in image heights, linear colour).
const LAMPS: [([f32; 2], f32, [f32; 3]); 3] = [
    ([0.40, 0.35], 0.10, [12.0, 8.0, 3.0]),
    ([0.95, 0.60], 0.06, [2.0, 5.0, 10.0]),
    ([1.40, 0.30], 0.04, [6.0, 6.0, 6.0]),
];

/// The HDR input at texel (x, y): a dim sky, three lamps far above the threshold and a bar
/// one texel thick, in linear light with alpha 1. Lengths are in image heights, so the
/// picture keeps its layout at any size.
pub fn scene_texel(x: u32, y: u32, width: u32, height: u32) -> [f32; 4] {
    let h = height as f32;
    let (u, v) = ((x as f32 + 0.5) / h, (y as f32 + 0.5) / h);
    let lamp = LAMPS.iter().find(|([cx, cy], r, _)| {
        let (dx, dy) = (u - cx, v - cy);
        dx * dx + dy * dy <= r * r
    });
    let bar_row = (0.8 * h) as u32;
    let in_bar = y == bar_row && x >= width / 8 && x < width - width / 8;
    match (lamp, in_bar) {
        (Some((_, _, [r, g, b])), _) => [*r, *g, *b, 1.0],
        (None, true) => [3.0, 1.5, 0.5, 1.0],
        (None, false) => sky(v),
    }
}

/// A dim sky, bluer towards the top, `v` image heights down; far below the threshold.
fn sky(v: f32) -> [f32; 4] {
    let blue = 0.10 + 0.08 * (1.0 - v);
    [0.02 + 0.04 * v, 0.03 + 0.05 * v, blue, 1.0]
}

/// The size the plan resolved for the graph's `width` and `height` parameters.
pub fn plan_size(plan: &Plan) -> Result<(u32, u32)> {
    let param = |name: &str| {
        plan.params
            .get(name)
            .map(|v| *v as u32)
            .ok_or_else(|| format!("the plan has no `{name}` parameter"))
    };
    Ok((param("width")?, param("height")?))
}

/// The input as a texture the executor can import: the declared format and size, sampled
/// by the passes and written once here.
fn upload_scene(gpu: &Gpu, width: u32, height: u32) -> wgpu::Texture {
    let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("scene"),
        size: wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba32Float,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    let texels: Vec<[f32; 4]> = (0..height)
        .flat_map(|y| (0..width).map(move |x| scene_texel(x, y, width, height)))
        .collect();
    gpu.queue.write_texture(
        texture.as_image_copy(),
        bytemuck::cast_slice(&texels),
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(width * 16),
            rows_per_image: Some(height),
        },
        texture.size(),
    );
    texture
}

/// Realises the plan, binds the procedural input and the settings, and runs one frame.
pub fn render(gpu: &Gpu, plan: &Plan, settings: &Settings) -> Result<Rendered> {
    let (width, height) = plan_size(plan)?;
    let mut executor = Executor::new(gpu, plan, &example_dir())?;
    executor.import_texture("scene", upload_scene(gpu, width, height))?;
    executor.set_uniform("settings", settings)?;
    let stats = executor.run_frame()?;
    Ok(Rendered { executor, stats })
}
