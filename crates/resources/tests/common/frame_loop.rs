//! The host side of `graphs/frame_loop.ron`: its uniform blocks, its imported textures and
//! buffers filled with known values, and the texels a frame must produce from them.

use super::{executor, gpu, plan, Shade};
use bytemuck::{Pod, Zeroable};
use epigraph_resources::Executor;

/// Width and height of every texture of the loop graph.
pub const SIZE: (u32, u32) = (16, 8);

/// The shade block the loop tests set: table = (x + 10 y) * 2 + 1.
pub const SHADE: Shade = Shade::new(2.0, 1.0);

/// The `mix` block of `loop_mix.wgsl`: kernel weights and the kernel's mode (0: constant).
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
pub struct Mix {
    pub weights: [f32; 4],
    pub mode: [u32; 4],
}

/// The mix block the loop tests set.
pub const MIX: Mix = Mix {
    weights: [0.5, 0.25, 0.125, 1.0],
    mode: [0; 4],
};

/// The loop graph on an executor with both uniform blocks set, no import bound.
pub fn loop_executor() -> Executor {
    let mut ex = executor(&plan("frame_loop.ron", &[]));
    ex.set_uniform("shade", &SHADE).unwrap();
    ex.set_uniform("mix", &MIX).unwrap();
    ex
}

/// `mixed` of the loop graph under [`MIX`], in f64, row-major.
pub fn expected_mixed() -> Vec<f64> {
    let w = MIX.weights.map(f64::from);
    let sample = |x: f64| -> f64 {
        let q = 16.0 + x * (29.0 + x * (20.0 + x * 5.0));
        let c = -(x * (35.0 - 35.0 * x * x) / 16.0);
        (0..3)
            .map(|i| (-w[i] * q.sqrt()).exp() * (w[i] * (1.0 + c * c) + w[3]) * 35.0 / q.sqrt())
            .sum()
    };
    (0..SIZE.1)
        .flat_map(|y| {
            (0..SIZE.0).map(move |x| {
                let v = f64::from(super::ramp(x, y));
                v + sample(v) * 0.5 + sample(v + 0.5) + sample(v + 1.0) * 0.5
            })
        })
        .collect()
}

/// A host input of the loop graph: texel (x, y) holds `value(x, y)`.
pub struct HostInput {
    pub texture: wgpu::Texture,
    pub value: fn(u32, u32) -> f32,
}

/// A host buffer of the loop graph: element x holds `value(x)`.
pub struct HostBuffer {
    pub buffer: wgpu::Buffer,
    pub value: fn(u32) -> f32,
}

/// A texture of the loop graph's size and format with `usage`.
pub fn texture(label: &str, usage: wgpu::TextureUsages) -> wgpu::Texture {
    gpu().device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width: SIZE.0,
            height: SIZE.1,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::R32Float,
        usage,
        view_formats: &[],
    })
}

/// An input texture holding `value` at every texel (copyable both ways, so that it can
/// also be a host's staging texture).
pub fn host_input(value: fn(u32, u32) -> f32) -> HostInput {
    let usage = wgpu::TextureUsages::TEXTURE_BINDING
        | wgpu::TextureUsages::COPY_DST
        | wgpu::TextureUsages::COPY_SRC;
    let texture = texture("host_in", usage);
    let texels: Vec<f32> = (0..SIZE.1)
        .flat_map(|y| (0..SIZE.0).map(move |x| value(x, y)))
        .collect();
    gpu().queue.write_texture(
        texture.as_image_copy(),
        bytemuck::cast_slice(&texels),
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(SIZE.0 * 4),
            rows_per_image: Some(SIZE.1),
        },
        texture.size(),
    );
    HostInput { texture, value }
}

/// A storage buffer holding `value(x)` for x in 0..16.
pub fn host_buffer(value: fn(u32) -> f32) -> HostBuffer {
    let buffer = gpu().device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("host_buf"),
        size: u64::from(SIZE.0) * 4,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let values: Vec<f32> = (0..SIZE.0).map(value).collect();
    gpu()
        .queue
        .write_buffer(&buffer, 0, bytemuck::cast_slice(&values));
    HostBuffer { buffer, value }
}

/// A render target the host reads back (its swapchain image in small).
pub fn target() -> wgpu::Texture {
    texture(
        "target",
        wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
    )
}

/// What the loop graph writes to its target for these inputs under [`SHADE`], row-major.
pub fn expected(input: &HostInput, buffer: &HostBuffer) -> Vec<f32> {
    (0..SIZE.1)
        .flat_map(|y| {
            (0..SIZE.0).map(move |x| {
                let table = (x % 8 + 10 * (y % 2)) as f32 * SHADE.scale + SHADE.offset;
                (input.value)(x, y) + (buffer.value)(x) + table + super::ramp(x, y)
            })
        })
        .collect()
}

/// A target's texels read straight from the texture (whether or not it is imported now).
pub fn read_target(texture: &wgpu::Texture) -> Vec<f32> {
    let bytes = epigraph_resources::readback::read_texture(&gpu().device, &gpu().queue, texture, 4)
        .unwrap_or_else(|e| panic!("{e}"));
    bytemuck::pod_collect_to_vec(&bytes)
}
