//! Reading textures and buffers back as f32 values.

use wgpu::TextureFormat;

/// A resource's contents as f32 values, row-major, channels interleaved.
#[derive(Debug, Clone, PartialEq)]
pub struct Readback {
    /// Texels per row (values for a buffer).
    pub width: u32,
    /// Rows (1 for a buffer).
    pub height: u32,
    /// Depth slices or array layers (1 for a buffer).
    pub layers: u32,
    /// Values per texel.
    pub channels: u32,
    /// `width * height * layers * channels` values.
    pub data: Vec<f32>,
}

impl Readback {
    /// The channels of texel (x, y) of layer 0.
    pub fn texel(&self, x: u32, y: u32) -> &[f32] {
        let c = self.channels as usize;
        let i = (y as usize * self.width as usize + x as usize) * c;
        &self.data[i..i + c]
    }
}

/// Turns tightly packed texels into f32 values.
pub(crate) type Decode = fn(&[u8]) -> Vec<f32>;

/// Channel count and decoder of a readable format; `None` if not supported.
pub(crate) fn decoder(format: TextureFormat) -> Option<(u32, Decode)> {
    use TextureFormat as F;
    Some(match format {
        F::R32Float | F::Depth32Float => (1, decode_f32),
        F::Rg32Float => (2, decode_f32),
        F::Rgba32Float => (4, decode_f32),
        F::R16Float => (1, decode_f16),
        F::Rg16Float => (2, decode_f16),
        F::Rgba16Float => (4, decode_f16),
        F::R32Uint => (1, decode_u32),
        F::Rg32Uint => (2, decode_u32),
        F::Rgba32Uint => (4, decode_u32),
        F::R32Sint => (1, decode_i32),
        F::R8Unorm => (1, decode_unorm8),
        F::Rg8Unorm => (2, decode_unorm8),
        F::Rgba8Unorm => (4, decode_unorm8),
        F::Rgba8UnormSrgb => (4, decode_srgb8),
        F::Bgra8Unorm => (4, |b| swap_rb(decode_unorm8(b))),
        F::Bgra8UnormSrgb => (4, |b| swap_rb(decode_srgb8(b))),
        _ => return None,
    })
}

/// Little-endian f32 values.
pub(crate) fn decode_f32(b: &[u8]) -> Vec<f32> {
    b.chunks_exact(4)
        .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect()
}

fn decode_u32(b: &[u8]) -> Vec<f32> {
    b.chunks_exact(4)
        .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]) as f32)
        .collect()
}

fn decode_i32(b: &[u8]) -> Vec<f32> {
    b.chunks_exact(4)
        .map(|c| i32::from_le_bytes([c[0], c[1], c[2], c[3]]) as f32)
        .collect()
}

fn decode_f16(b: &[u8]) -> Vec<f32> {
    b.chunks_exact(2)
        .map(|c| f16_to_f32(u16::from_le_bytes([c[0], c[1]])))
        .collect()
}

fn decode_unorm8(b: &[u8]) -> Vec<f32> {
    b.iter().map(|&v| f32::from(v) / 255.0).collect()
}

/// sRGB formats decode to the linear values a shader reads; alpha stays linear.
fn decode_srgb8(b: &[u8]) -> Vec<f32> {
    b.iter()
        .enumerate()
        .map(|(i, &v)| {
            let x = f32::from(v) / 255.0;
            if i % 4 == 3 {
                x
            } else {
                srgb_to_linear(x)
            }
        })
        .collect()
}

fn swap_rb(mut v: Vec<f32>) -> Vec<f32> {
    for px in v.chunks_exact_mut(4) {
        px.swap(0, 2);
    }
    v
}

/// The sRGB transfer function's inverse.
fn srgb_to_linear(x: f32) -> f32 {
    if x <= 0.04045 {
        x / 12.92
    } else {
        ((x + 0.055) / 1.055).powf(2.4)
    }
}

/// The sRGB transfer function.
pub(crate) fn linear_to_srgb(x: f32) -> f32 {
    if x <= 0.003_130_8 {
        x * 12.92
    } else {
        1.055 * x.powf(1.0 / 2.4) - 0.055
    }
}

/// IEEE half to single precision.
fn f16_to_f32(h: u16) -> f32 {
    let sign = u32::from(h >> 15) << 31;
    let exp = u32::from((h >> 10) & 0x1f);
    let mant = u32::from(h & 0x3ff);
    let bits = match (exp, mant) {
        (0, 0) => sign,
        // Subnormal: value = mant * 2^-24.
        (0, m) => return f32::from_bits(sign) + (m as f32) * (-24f32).exp2() * sign_of(h),
        (0x1f, 0) => sign | 0x7f80_0000,
        (0x1f, m) => sign | 0x7f80_0000 | (m << 13),
        (e, m) => sign | ((e + 112) << 23) | (m << 13),
    };
    f32::from_bits(bits)
}

fn sign_of(h: u16) -> f32 {
    if h >> 15 == 1 {
        -1.0
    } else {
        1.0
    }
}

/// Maps a MAP_READ buffer, waits, and returns its bytes.
pub(crate) fn map_read(device: &wgpu::Device, buffer: &wgpu::Buffer) -> Result<Vec<u8>, String> {
    let (tx, rx) = std::sync::mpsc::channel();
    buffer.map_async(wgpu::MapMode::Read, .., move |r| {
        let _ = tx.send(r);
    });
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| e.to_string())?;
    rx.recv()
        .map_err(|e| e.to_string())?
        .map_err(|e| e.to_string())?;
    let bytes = buffer
        .get_mapped_range(..)
        .map_err(|e| e.to_string())?
        .to_vec();
    buffer.unmap();
    Ok(bytes)
}

/// Copies a buffer range to a staging buffer and reads it.
pub fn read_buffer(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    source: &wgpu::Buffer,
    offset: u64,
    size: u64,
) -> Result<Vec<u8>, String> {
    let staging = staging(device, size);
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.copy_buffer_to_buffer(source, offset, &staging, 0, size);
    queue.submit([encoder.finish()]);
    map_read(device, &staging)
}

/// Copies mip 0 of every layer or slice of a texture and returns tightly packed rows; waits
/// for the GPU.
pub fn read_texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    texel_bytes: u32,
) -> Result<Vec<u8>, String> {
    let copy = TextureCopy::submit(device, queue, texture, texel_bytes);
    let bytes = map_read(device, &copy.buffer)?;
    Ok(copy.packed(&bytes))
}

/// [`read_texture`] without waiting: `done` gets the packed rows once the buffer is mapped,
/// from whatever polls the device (natively) or from the browser's event loop (the web).
pub fn read_texture_later(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    texel_bytes: u32,
    done: impl FnOnce(Result<Vec<u8>, String>) + wgpu::WasmNotSend + 'static,
) {
    let copy = TextureCopy::submit(device, queue, texture, texel_bytes);
    let buffer = copy.buffer.clone();
    buffer.map_async(wgpu::MapMode::Read, .., move |mapped| {
        let packed = mapped.map_err(|e| e.to_string()).and_then(|()| {
            let view = copy
                .buffer
                .get_mapped_range(..)
                .map_err(|e| e.to_string())?;
            let packed = copy.packed(&view);
            drop(view);
            copy.buffer.unmap();
            Ok(packed)
        });
        done(packed);
    });
}

/// A texture's mip 0 copied into a staging buffer with rows padded to wgpu's alignment.
struct TextureCopy {
    buffer: wgpu::Buffer,
    row: u32,
    padded: u32,
}

impl TextureCopy {
    /// Records and submits the copy.
    fn submit(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        texture: &wgpu::Texture,
        texel_bytes: u32,
    ) -> TextureCopy {
        let size = texture.size();
        let row = size.width * texel_bytes;
        let padded =
            row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let total =
            u64::from(padded) * u64::from(size.height) * u64::from(size.depth_or_array_layers);
        let buffer = staging(device, total);
        let aspect = if texture.format().is_depth_stencil_format() {
            wgpu::TextureAspect::DepthOnly
        } else {
            wgpu::TextureAspect::All
        };
        let mut encoder = device.create_command_encoder(&Default::default());
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded),
                    rows_per_image: Some(size.height),
                },
            },
            size,
        );
        queue.submit([encoder.finish()]);
        TextureCopy {
            buffer,
            row,
            padded,
        }
    }

    /// The mapped bytes without the row padding.
    fn packed(&self, bytes: &[u8]) -> Vec<u8> {
        bytes
            .chunks_exact(self.padded as usize)
            .flat_map(|r| &r[..self.row as usize])
            .copied()
            .collect()
    }
}

fn staging(device: &wgpu::Device, size: u64) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_floats_decode_exactly() {
        assert_eq!(f16_to_f32(0x3c00), 1.0);
        assert_eq!(f16_to_f32(0xc000), -2.0);
        assert_eq!(f16_to_f32(0x3555), 0.333_251_95);
        assert_eq!(f16_to_f32(0x7bff), 65504.0);
        assert_eq!(f16_to_f32(0x0001), 5.960_464_5e-8);
        assert_eq!(f16_to_f32(0x8001), -5.960_464_5e-8);
        assert_eq!(f16_to_f32(0x7c00), f32::INFINITY);
        assert!(f16_to_f32(0x7e00).is_nan());
    }

    #[test]
    fn srgb_round_trips_and_bgra_swaps() {
        for v in [0.0, 0.002, 0.2, 0.5, 1.0] {
            assert!((srgb_to_linear(linear_to_srgb(v)) - v).abs() < 1e-6);
        }
        let (channels, decode) = decoder(TextureFormat::Bgra8Unorm).unwrap();
        assert_eq!(channels, 4);
        assert_eq!(decode(&[255, 0, 51, 255]), vec![0.2, 0.0, 1.0, 1.0]);
        assert!(decoder(TextureFormat::Bc1RgbaUnorm).is_none());
    }
}
