//! Reads a texture's RGBA8 texels back without waiting: the copy is submitted now and the
//! returned promise resolves once the browser has mapped the buffer, so the page's frame loop
//! keeps running meanwhile.

use js_sys::{Promise, Uint8Array};
use wasm_bindgen::JsValue;

/// Bytes per texel of the 8-bit RGBA formats this reads.
const TEXEL_BYTES: u32 = 4;

/// A promise of `texture`'s texels, rows top to bottom, `width * 4` bytes each (the copy's
/// 256-byte row padding removed); rejected with the map error's text.
pub fn read_rgba8(device: &wgpu::Device, queue: &wgpu::Queue, texture: &wgpu::Texture) -> Promise {
    let size = texture.size();
    let row = size.width * TEXEL_BYTES;
    let padded =
        row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("frame pixels"),
        size: u64::from(padded) * u64::from(size.height),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("frame pixels"),
    });
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(size.height),
            },
        },
        wgpu::Extent3d {
            depth_or_array_layers: 1,
            ..size
        },
    );
    queue.submit([encoder.finish()]);
    Promise::new(&mut |resolve, reject| {
        let mapped = buffer.clone();
        buffer
            .slice(..)
            .map_async(wgpu::MapMode::Read, move |result| {
                match result
                    .map_err(|e| e.to_string())
                    .and_then(|()| unpadded(&mapped, row, padded))
                {
                    Ok(texels) => {
                        let array = Uint8Array::from(texels.as_slice());
                        let _ = resolve.call1(&JsValue::NULL, &array);
                    }
                    Err(e) => {
                        let _ = reject.call1(&JsValue::NULL, &JsValue::from_str(&e));
                    }
                }
            });
    })
}

/// The mapped buffer's rows without their padding; the buffer is unmapped after.
fn unpadded(buffer: &wgpu::Buffer, row: u32, padded: u32) -> Result<Vec<u8>, String> {
    let view = buffer.get_mapped_range(..).map_err(|e| e.to_string())?;
    let texels = view
        .chunks(padded as usize)
        .flat_map(|line| &line[..row as usize])
        .copied()
        .collect();
    drop(view);
    buffer.unmap();
    Ok(texels)
}
