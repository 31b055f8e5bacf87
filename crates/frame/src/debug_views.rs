//! Debug views of one epipolar frame, as images: the sample classification over the screen
//! (ray-marched, interpolated) and in epipolar space (also invalid), the slice end points,
//! and the pixels the fix-up pass marched. Built from a [`FrameDriver`]'s readbacks.

use crate::{FrameDriver, FrameError};
use epigraph_passes_scatter::epipolar::{INVALID_NDC, INVALID_Z};
use epigraph_resources::Readback;

/// Ray-marching sample colour.
pub const MARCHED: [f32; 3] = [1.0, 0.15, 0.1];
/// Interpolated sample colour.
pub const INTERPOLATED: [f32; 3] = [0.1, 0.6, 1.0];
/// Invalid sample colour (epipolar space only: invalid samples lie off screen).
pub const INVALID: [f32; 3] = [0.25, 0.25, 0.25];
/// Slice entry colour.
pub const ENTRY: [f32; 3] = [0.2, 1.0, 0.2];
/// Slice exit colour (where it lies on screen; rescaled exits beyond are not drawn).
pub const EXIT: [f32; 3] = [1.0, 0.9, 0.1];
/// Fix-up pixel colour.
pub const FIXED_UP: [f32; 3] = [1.0, 0.2, 1.0];

/// How many samples of each class a frame had.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SampleCounts {
    /// Samples that were ray marched.
    pub marched: usize,
    /// Valid samples interpolated from two ray-marching samples.
    pub interpolated: usize,
    /// Samples off screen or on a slice that misses it.
    pub invalid: usize,
    /// Pixels the fix-up pass marched.
    pub fixed_up: usize,
}

/// The views of one frame, each an RGBA image.
pub struct DebugViews {
    /// Classification over the dimmed frame, one dot per on-screen sample.
    pub samples_screen: Readback,
    /// Classification in epipolar space: x = sample, y = slice.
    pub samples_epipolar: Readback,
    /// Lines from each slice's entry towards its exit, entries and exits marked.
    pub end_points: Readback,
    /// Fix-up pixels over the dimmed frame.
    pub fixup_mask: Readback,
    /// The counts behind them.
    pub counts: SampleCounts,
}

/// A blank (or dimmed copy of `base`) RGBA image.
fn canvas(width: u32, height: u32, base: Option<&Readback>) -> Readback {
    let mut data = vec![0.0; (width * height * 4) as usize];
    for (i, texel) in data.chunks_mut(4).enumerate() {
        if let Some(b) = base {
            let source = &b.data[i * b.channels as usize..];
            for (t, v) in texel[..3].iter_mut().zip(source) {
                *t = 0.25 * v.clamp(0.0, 1.0);
            }
        }
        texel[3] = 1.0;
    }
    Readback {
        width,
        height,
        layers: 1,
        channels: 4,
        data,
    }
}

fn put(image: &mut Readback, x: i64, y: i64, colour: [f32; 3]) {
    if x < 0 || y < 0 || x >= i64::from(image.width) || y >= i64::from(image.height) {
        return;
    }
    let i = ((y as u32 * image.width + x as u32) * 4) as usize;
    image.data[i..i + 3].copy_from_slice(&colour);
}

/// Pixel holding an NDC position (y up).
fn pixel_of(ndc: [f32; 2], width: u32, height: u32) -> (i64, i64) {
    let x = ((ndc[0] * 0.5 + 0.5) * width as f32).floor() as i64;
    let y = ((0.5 - ndc[1] * 0.5) * height as f32).floor() as i64;
    (x, y)
}

/// Sample classes of an N x S frame: marched samples are the texels the ray march wrote
/// (alpha 1), interpolated ones have a valid depth, the rest are invalid.
fn classify(initial: &Readback, z: &Readback) -> Vec<[f32; 3]> {
    (0..(z.width * z.height) as usize)
        .map(|i| {
            if z.data[i * z.channels as usize] == INVALID_Z {
                INVALID
            } else if initial.data[i * 4 + 3] == 1.0 {
                MARCHED
            } else {
                INTERPOLATED
            }
        })
        .collect()
}

/// Draws the line from `a` to `b` (NDC) one pixel step at a time.
fn line(image: &mut Readback, a: [f32; 2], b: [f32; 2], colour: [f32; 3]) {
    let (w, h) = (image.width, image.height);
    let (pa, pb) = (pixel_of(a, w, h), pixel_of(b, w, h));
    let steps = (pb.0 - pa.0)
        .abs()
        .max((pb.1 - pa.1).abs())
        .clamp(1, 1 << 16);
    for s in 0..=steps {
        let t = s as f32 / steps as f32;
        let p = [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
        let (x, y) = pixel_of(p, w, h);
        put(image, x, y, colour);
    }
}

/// Reads the frame's epipolar intermediates and draws every view; `line_every` slices get a
/// line in the end-point view (all get their dots).
pub fn debug_views(driver: &FrameDriver, line_every: usize) -> Result<DebugViews, FrameError> {
    let [width, height] = driver.screen();
    let frame = driver.final_image()?;
    let coords = driver.read("scatter/coordinates")?;
    let z = driver.read("scatter/epipolar_z")?;
    let initial = driver.read("scatter/initial_inscatter")?;
    let ends = driver.read("scatter/slice_end_points")?;
    let classes = classify(&initial, &z);

    let mut counts = SampleCounts::default();
    let mut samples_epipolar = canvas(z.width, z.height, None);
    let mut samples_screen = canvas(width, height, Some(&frame));
    for (i, class) in classes.iter().enumerate() {
        match *class {
            MARCHED => counts.marched += 1,
            INTERPOLATED => counts.interpolated += 1,
            _ => counts.invalid += 1,
        }
        let (x, y) = (i as u32 % z.width, i as u32 / z.width);
        put(&mut samples_epipolar, x.into(), y.into(), *class);
    }
    // Interpolated dots first, so that marched ones stay visible where they share a pixel.
    for wanted in [INTERPOLATED, MARCHED] {
        for (i, class) in classes.iter().enumerate().filter(|(_, c)| **c == wanted) {
            let c = &coords.data[i * coords.channels as usize..];
            let (x, y) = pixel_of([c[0], c[1]], width, height);
            put(&mut samples_screen, x, y, *class);
        }
    }

    let mut end_points = canvas(width, height, None);
    let slices = ends.width as usize;
    let end = |s: usize| {
        let e = &ends.data[s * ends.channels as usize..];
        ([e[0], e[1]], [e[2], e[3]])
    };
    for s in (0..slices).step_by(line_every.max(1)) {
        let (entry, exit) = end(s);
        if entry[0] != INVALID_NDC {
            line(&mut end_points, entry, exit, [0.35, 0.35, 0.35]);
        }
    }
    for s in 0..slices {
        let (entry, exit) = end(s);
        if entry[0] != INVALID_NDC {
            let (x, y) = pixel_of(exit, width, height);
            put(&mut end_points, x, y, EXIT);
            let (x, y) = pixel_of(entry, width, height);
            put(&mut end_points, x, y, ENTRY);
        }
    }

    let mut fixup_mask = canvas(width, height, Some(&frame));
    let fixups = driver.read("scatter/fixup_count")?.data[0].to_bits() as usize;
    let list = driver.read("scatter/fixup_list")?;
    for v in list.data.iter().take(fixups) {
        let p = v.to_bits();
        put(
            &mut fixup_mask,
            (p % width).into(),
            (p / width).into(),
            FIXED_UP,
        );
    }
    counts.fixed_up = fixups;
    Ok(DebugViews {
        samples_screen,
        samples_epipolar,
        end_points,
        fixup_mask,
        counts,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn readback(width: u32, channels: u32, data: Vec<f32>) -> Readback {
        Readback {
            width,
            height: 1,
            layers: 1,
            channels,
            data,
        }
    }

    #[test]
    fn samples_are_classified_by_depth_and_written_texels() {
        let z = readback(3, 1, vec![INVALID_Z, 2.0, 3.0]);
        // Texel 2 was written by the ray march (alpha 1); texel 0 is invalid whatever it holds.
        let initial = readback(
            3,
            4,
            vec![0.0, 0.0, 0.0, 1.0, 0.5, 0.5, 0.5, 0.0, 1.0, 1.0, 1.0, 1.0],
        );
        assert_eq!(classify(&initial, &z), [INVALID, INTERPOLATED, MARCHED]);
    }

    #[test]
    fn ndc_corners_land_in_the_corner_pixels_and_lines_join_their_ends() {
        assert_eq!(pixel_of([-0.999, 0.999], 16, 8), (0, 0));
        assert_eq!(pixel_of([0.999, -0.999], 16, 8), (15, 7));
        let mut image = canvas(16, 8, None);
        line(&mut image, [-0.999, 0.999], [0.999, -0.999], ENTRY);
        let lit: Vec<usize> = image
            .data
            .chunks(4)
            .enumerate()
            .filter(|(_, t)| t[..3] == ENTRY)
            .map(|(i, _)| i)
            .collect();
        // 16 steps along x, every column once, from the top-left to the bottom-right pixel.
        assert_eq!((lit.len(), lit[0], *lit.last().unwrap()), (16, 0, 127));
    }
}
