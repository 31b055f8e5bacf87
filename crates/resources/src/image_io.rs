//! Writing readbacks as PNG (tone-mapped, sRGB-encoded) or linear float EXR.

use crate::error::ExecError;
use crate::readback::{linear_to_srgb, Readback};
use std::path::Path;

/// How linear values become displayable ones before sRGB encoding.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ToneMap {
    /// `min(x * exposure, 1)`.
    Clamp {
        /// Scale applied first.
        exposure: f32,
    },
    /// `y / (1 + y)` with `y = x * exposure`.
    Reinhard {
        /// Scale applied first.
        exposure: f32,
    },
}

impl ToneMap {
    /// Maps one linear value to [0, 1].
    pub fn apply(self, x: f32) -> f32 {
        let y = match self {
            ToneMap::Clamp { exposure } => x * exposure,
            ToneMap::Reinhard { exposure } => {
                let y = (x * exposure).max(0.0);
                y / (1.0 + y)
            }
        };
        if y.is_nan() {
            0.0
        } else {
            y.clamp(0.0, 1.0)
        }
    }
}

/// Layer 0 as RGB triples: one channel is grey, two are red-green.
fn rgb(readback: &Readback) -> impl Iterator<Item = [f32; 3]> + '_ {
    let c = readback.channels as usize;
    let texels = readback.width as usize * readback.height as usize;
    readback
        .data
        .chunks_exact(c)
        .take(texels)
        .map(move |t| match c {
            1 => [t[0]; 3],
            2 => [t[0], t[1], 0.0],
            _ => [t[0], t[1], t[2]],
        })
}

/// Writes layer 0 as an 8-bit sRGB PNG after tone mapping.
pub fn save_png(readback: &Readback, path: &Path, tone: ToneMap) -> Result<(), ExecError> {
    let bytes: Vec<u8> = rgb(readback)
        .flat_map(|px| px.map(|v| (linear_to_srgb(tone.apply(v)) * 255.0 + 0.5) as u8))
        .collect();
    let image = image::RgbImage::from_raw(readback.width, readback.height, bytes)
        .ok_or_else(|| image_error(path, "pixel count does not match the size"))?;
    image
        .save(path)
        .map_err(|e| image_error(path, &e.to_string()))
}

/// Writes layer 0 as a linear 32-bit float RGBA EXR (alpha 1 below four channels).
pub fn save_exr(readback: &Readback, path: &Path) -> Result<(), ExecError> {
    let alpha = |i: usize| {
        if readback.channels == 4 {
            readback.data[i * 4 + 3]
        } else {
            1.0
        }
    };
    let values: Vec<f32> = rgb(readback)
        .enumerate()
        .flat_map(|(i, [r, g, b])| [r, g, b, alpha(i)])
        .collect();
    let image = image::Rgba32FImage::from_raw(readback.width, readback.height, values)
        .ok_or_else(|| image_error(path, "pixel count does not match the size"))?;
    image::DynamicImage::ImageRgba32F(image)
        .save(path)
        .map_err(|e| image_error(path, &e.to_string()))
}

fn image_error(path: &Path, message: &str) -> ExecError {
    ExecError::Image {
        path: path.to_owned(),
        message: message.to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gradient() -> Readback {
        Readback {
            width: 3,
            height: 2,
            layers: 1,
            channels: 2,
            data: vec![0.0, 0.25, 0.5, 1.0, 2.0, 4.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6],
        }
    }

    #[test]
    fn exr_round_trips_linear_values() {
        let path = std::env::temp_dir().join(format!("epigraph-{}.exr", std::process::id()));
        save_exr(&gradient(), &path).unwrap();
        let back = image::open(&path).unwrap().into_rgba32f();
        assert_eq!(back.dimensions(), (3, 2));
        assert_eq!(back.get_pixel(2, 0).0, [2.0, 4.0, 0.0, 1.0]);
        assert_eq!(back.get_pixel(0, 1).0, [0.1, 0.2, 0.0, 1.0]);
    }

    #[test]
    fn png_is_tone_mapped_and_srgb_encoded() {
        let path = std::env::temp_dir().join(format!("epigraph-{}.png", std::process::id()));
        save_png(&gradient(), &path, ToneMap::Reinhard { exposure: 1.0 }).unwrap();
        let back = image::open(&path).unwrap().into_rgb8();
        // 1.0 -> Reinhard 0.5 -> sRGB 0.7354 -> 188; 0.25 -> 0.2 -> 0.4845 -> 124.
        assert_eq!(back.get_pixel(0, 0).0, [0, 124, 0]);
        assert_eq!(back.get_pixel(1, 0).0[1], 188);
        assert_eq!(ToneMap::Clamp { exposure: 2.0 }.apply(0.75), 1.0);
    }
}
