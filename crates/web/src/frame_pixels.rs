//! Reads the frame's RGBA8 texels back without waiting: the copy is submitted now and the
//! returned promise resolves once the browser has mapped the buffer, so the page's frame loop
//! keeps running meanwhile.

use epigraph_resources::readback::read_texture_later;
use js_sys::{Promise, Uint8Array};
use wasm_bindgen::JsValue;

/// A promise of `texture`'s texels (an 8-bit RGBA format), rows top to bottom, `width * 4`
/// bytes each; rejected with the map error's text.
pub fn read_rgba8(device: &wgpu::Device, queue: &wgpu::Queue, texture: &wgpu::Texture) -> Promise {
    Promise::new(&mut |resolve, reject| {
        read_texture_later(device, queue, texture, 4, move |texels| match texels {
            Ok(texels) => {
                let _ = resolve.call1(&JsValue::NULL, &Uint8Array::from(texels.as_slice()));
            }
            Err(e) => {
                let _ = reject.call1(&JsValue::NULL, &JsValue::from_str(&e));
            }
        });
    })
}
