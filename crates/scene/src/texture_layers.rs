//! The base-colour textures of a mesh set as the layers of one 2D array a rasteriser samples:
//! layer 0 white (untextured materials read it), then each texture resampled to one square
//! layer size.

use crate::mesh::{MeshSet, Texture};

/// Largest layer side: bigger images are resampled down to it.
pub const MAX_LAYER_SIZE: u32 = 1024;

/// The array's texels.
#[derive(Debug, Clone, PartialEq)]
pub struct TextureLayers {
    /// Width and height of every layer.
    pub size: u32,
    /// Layer count: 1 + the set's textures.
    pub layers: u32,
    /// RGBA8 sRGB texels, layer after layer, row after row.
    pub rgba: Vec<u8>,
}

/// The layer side for `set`: the largest texture side rounded up to a power of two, at most
/// [`MAX_LAYER_SIZE`]; 1 without textures.
pub fn layer_size(set: &MeshSet) -> u32 {
    set.textures
        .iter()
        .map(|t| t.width.max(t.height).next_power_of_two())
        .max()
        .unwrap_or(1)
        .min(MAX_LAYER_SIZE)
}

impl MeshSet {
    /// Every texture as a layer of one array ([`TextureLayers`]).
    pub fn texture_layers(&self) -> TextureLayers {
        let size = layer_size(self);
        let layer = (size * size * 4) as usize;
        let mut rgba = vec![255u8; layer];
        for t in &self.textures {
            rgba.extend(resampled(t, size));
        }
        TextureLayers {
            size,
            layers: 1 + self.textures.len() as u32,
            rgba,
        }
    }
}

/// `t` at `size x size` texels: copied when it has that size, else bilinear with wrapping
/// (the texture repeats), texel centres to texel centres.
fn resampled(t: &Texture, size: u32) -> Vec<u8> {
    if t.width == size && t.height == size {
        return t.rgba.clone();
    }
    let (w, h) = (t.width as usize, t.height as usize);
    let texel = |x: isize, y: isize, c: usize| {
        let x = x.rem_euclid(w as isize) as usize;
        let y = y.rem_euclid(h as isize) as usize;
        f32::from(t.rgba[(y * w + x) * 4 + c])
    };
    let mut out = Vec::with_capacity((size * size * 4) as usize);
    for j in 0..size {
        let v = (j as f32 + 0.5) / size as f32 * h as f32 - 0.5;
        let (y0, fy) = (v.floor() as isize, v - v.floor());
        for i in 0..size {
            let u = (i as f32 + 0.5) / size as f32 * w as f32 - 0.5;
            let (x0, fx) = (u.floor() as isize, u - u.floor());
            for c in 0..4 {
                let top = texel(x0, y0, c) * (1.0 - fx) + texel(x0 + 1, y0, c) * fx;
                let bottom = texel(x0, y0 + 1, c) * (1.0 - fx) + texel(x0 + 1, y0 + 1, c) * fx;
                out.push((top * (1.0 - fy) + bottom * fy).round() as u8);
            }
        }
    }
    out
}
