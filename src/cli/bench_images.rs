//! The report's images: a thumbnail of a run's radiance and a map of its error against the
//! ground truth, written as PNGs beside the run's row, and PNG files as base64 data URIs.

use super::output::write_atomically;
use epigraph_frame::metrics::reinhard;
use epigraph_resources::{save_png, Readback, ToneMap};
use epigraph_scene::base64::encode;
use std::path::Path;

/// The widest thumbnail, in pixels: larger images shrink by a whole factor to fit.
pub const THUMB_WIDTH: u32 = 320;

/// The tone-mapped difference (largest channel) an error map draws white; black is none.
pub const ERROR_FULL_SCALE: f64 = 0.05;

/// The whole factor that brings `width` to at most [`THUMB_WIDTH`].
fn factor(width: u32) -> u32 {
    width.div_ceil(THUMB_WIDTH).max(1)
}

/// The width a report shows the thumbnail of a `width`-wide frame at: its own, or a whole
/// multiple of it at least 192 pixels for tiny frames.
pub fn shown_width(width: u32) -> u32 {
    let own = width.div_ceil(factor(width)).max(1);
    own * 192u32.div_ceil(own).max(1)
}

/// `image`'s RGB (layer 0) shrunk by [`factor`], each pixel reduced from its block by
/// `reduce` (a value per pixel of the block, in order) into three channels.
fn shrink(image: &Readback, reduce: impl Fn(&[[f32; 3]]) -> [f32; 3]) -> Readback {
    let k = factor(image.width);
    let (w, h) = (image.width.div_ceil(k), image.height.div_ceil(k));
    let c = image.channels as usize;
    let mut data = Vec::with_capacity((w * h * 3) as usize);
    let mut block = Vec::with_capacity((k * k) as usize);
    for y in 0..h {
        for x in 0..w {
            block.clear();
            for sy in y * k..((y + 1) * k).min(image.height) {
                for sx in x * k..((x + 1) * k).min(image.width) {
                    let i = (sy * image.width + sx) as usize * c;
                    let px = &image.data[i..i + c.min(3)];
                    block.push([0, 1, 2].map(|j| px.get(j).copied().unwrap_or(0.0)));
                }
            }
            data.extend(reduce(&block));
        }
    }
    Readback {
        width: w,
        height: h,
        layers: 1,
        channels: 3,
        data,
    }
}

/// The radiance shrunk to thumbnail size, each pixel the mean of its block.
pub fn thumbnail(image: &Readback) -> Readback {
    shrink(image, |block| {
        let n = block.len().max(1) as f32;
        [0, 1, 2].map(|j| block.iter().map(|p| p[j]).sum::<f32>() / n)
    })
}

/// Per pixel the largest tone-mapped channel difference to `truth` (what the p99 figure
/// ranks), the largest of each block at thumbnail size, coloured black, red, yellow, white
/// up to [`ERROR_FULL_SCALE`]; `None` when the sizes differ.
pub fn error_map(image: &Readback, truth: &Readback) -> Option<Readback> {
    let same = (image.width, image.height) == (truth.width, truth.height);
    if !same || image.channels < 3 || truth.channels < 3 {
        return None;
    }
    let (c, t) = (image.channels as usize, truth.channels as usize);
    let pixels = (image.width * image.height) as usize;
    let mut errors = Vec::with_capacity(pixels * 3);
    for p in 0..pixels {
        let e = (0..3)
            .map(|k| {
                let a = f64::from(image.data[p * c + k]);
                let b = f64::from(truth.data[p * t + k]);
                (reinhard(a) - reinhard(b)).abs()
            })
            .fold(0.0, f64::max) as f32;
        errors.extend([e, e, e]);
    }
    let errors = Readback {
        data: errors,
        channels: 3,
        layers: 1,
        ..*image
    };
    Some(shrink(&errors, |block| {
        let worst = block.iter().map(|p| p[0]).fold(0.0, f32::max);
        heat(f64::from(worst) / ERROR_FULL_SCALE)
    }))
}

/// Black to red to yellow to white over `t` in [0, 1], as linear values whose sRGB encoding
/// is that ramp.
fn heat(t: f64) -> [f32; 3] {
    let t = t.clamp(0.0, 1.0) * 3.0;
    [t, t - 1.0, t - 2.0].map(|v| srgb_to_linear(v.clamp(0.0, 1.0)) as f32)
}

fn srgb_to_linear(v: f64) -> f64 {
    if v <= 0.04045 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

/// Writes a radiance thumbnail, Reinhard-tone-mapped as the back buffer shows it.
pub fn save_radiance(image: &Readback, path: &Path) -> Result<(), String> {
    save(image, path, ToneMap::Reinhard { exposure: 1.0 })
}

/// Writes an error map ([`error_map`]) as its colours.
pub fn save_error_map(map: &Readback, path: &Path) -> Result<(), String> {
    save(map, path, ToneMap::Clamp { exposure: 1.0 })
}

fn save(image: &Readback, path: &Path, tone: ToneMap) -> Result<(), String> {
    write_atomically(path, |tmp| {
        save_png(image, tmp, tone).map_err(|e| e.to_string())
    })
}

/// The PNG file at `path` as a `data:image/png;base64,...` URI.
pub fn png_data_uri(path: &Path) -> Result<String, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(format!("data:image/png;base64,{}", encode(&bytes)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thumbnails_average_and_error_maps_keep_the_worst_pixel_of_a_block() {
        // 640 wide shrinks by 2: one bright pixel in a 2x2 block.
        let truth = Readback {
            width: 640,
            height: 4,
            layers: 1,
            channels: 4,
            data: vec![0.0; 640 * 4 * 4],
        };
        let mut spot = truth.clone();
        spot.data[(640 + 3) * 4] = 1.0;
        let thumb = thumbnail(&spot);
        assert_eq!((thumb.width, thumb.height, thumb.channels), (320, 2, 3));
        assert_eq!(thumb.data[3], 0.25, "the mean of the block at (1, 0)");
        let map = error_map(&spot, &truth).expect("same size");
        assert_eq!((map.width, map.height), (320, 2));
        // reinhard(1) = 0.5, over the full scale: white at the block, black elsewhere.
        assert_eq!(&map.data[3..6], &[1.0, 1.0, 1.0]);
        assert_eq!(&map.data[0..3], &[0.0, 0.0, 0.0]);
        let small = Readback {
            width: 4,
            data: vec![0.0; 4 * 4 * 4],
            ..truth
        };
        assert!(error_map(&small, &spot).is_none());
    }

    #[test]
    fn tiny_frames_are_shown_at_a_whole_multiple_of_at_least_192_pixels() {
        assert_eq!(shown_width(64), 192);
        assert_eq!(shown_width(100), 200);
        assert_eq!(shown_width(320), 320);
        // 1280 shrinks by 4 to 320, 2560 by 8.
        assert_eq!(shown_width(1280), 320);
        assert_eq!(shown_width(2560), 320);
    }
}
