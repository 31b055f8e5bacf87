//! Per-frame stability figures from readbacks: non-finite and unfilled pixels, the
//! inscattering error against brute force, and the temporal ratio over a small motion.

use epigraph_resources::Readback;

/// Counts and error of one frame of the variant against the brute-force frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameFigures {
    /// Pixels with a NaN or infinite channel in the variant's radiance.
    pub non_finite: usize,
    /// Pixels no pass wrote: alpha is not the 1 every writer stores (fresh textures hold 0).
    pub unfilled: usize,
    /// RMSE of the inscattering (RGB) over `scale`.
    pub error: f64,
    /// The brute force's brightest inscattering channel, at least [`RADIANCE_FLOOR`] of its
    /// brightest radiance channel.
    pub scale: f64,
}

/// Share of the frame's peak radiance below which the error's scale does not go: the
/// inscattering is recovered from f16 radiance (relative precision 2^-11), so a frame with
/// almost none is judged at the scale of what it shows.
pub const RADIANCE_FLOOR: f64 = 0.01;

/// Pixels of a screen-sized readback.
fn pixels(r: &Readback) -> usize {
    r.width as usize * r.height as usize
}

/// RGB values of pixel `p`.
fn rgb(r: &Readback, p: usize) -> &[f32] {
    let c = r.channels as usize;
    &r.data[p * c..p * c + 3]
}

/// Largest RGB value of a frame, over the pixels `skip` does not flag.
fn peak(r: &Readback, skip: &[bool]) -> f64 {
    (0..pixels(r))
        .filter(|&p| !skipped(skip, p))
        .flat_map(|p| rgb(r, p))
        .map(|v| f64::from(*v))
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max)
}

/// Whether pixel `p` is left out of the error and the changes: `skip` holds one flag a pixel,
/// or nothing (every pixel counts).
fn skipped(skip: &[bool], p: usize) -> bool {
    skip.get(p).copied().unwrap_or(false)
}

/// The pixels either of two `skip` lists flags (either may be empty: nothing flagged).
pub fn skip_either(a: &[bool], b: &[bool]) -> Vec<bool> {
    (0..a.len().max(b.len()))
        .map(|p| skipped(a, p) || skipped(b, p))
        .collect()
}

/// The figures of a frame: `radiance` is the variant's scattered radiance (four channels),
/// `inscatter` and `reference` the variant's and the brute force's inscattering,
/// `reference_radiance` the brute force's radiance. Pixels `skip` flags (the sun's disc,
/// which is not inscattering: [`super::outdoor_cases::sun_disc_pixels`]) are left out of the
/// error and its scale, not of the NaN/Inf and unfilled counts.
pub fn frame_figures(
    radiance: &Readback,
    inscatter: &Readback,
    reference: &Readback,
    reference_radiance: &Readback,
    skip: &[bool],
) -> FrameFigures {
    let c = radiance.channels as usize;
    let n = pixels(radiance);
    let non_finite = (0..n)
        .filter(|&p| {
            radiance.data[p * c..(p + 1) * c]
                .iter()
                .any(|v| !v.is_finite())
        })
        .count();
    let unfilled = (0..n)
        .filter(|&p| c < 4 || (radiance.data[p * c + 3] - 1.0).abs() > 1e-3)
        .count();
    let mut sq = 0.0;
    let mut counted = 0;
    for p in (0..n.min(pixels(reference))).filter(|&p| !skipped(skip, p)) {
        counted += 1;
        for (a, b) in rgb(inscatter, p).iter().zip(rgb(reference, p)) {
            let d = f64::from(*a) - f64::from(*b);
            sq += if d.is_finite() { d * d } else { f64::INFINITY };
        }
    }
    let rmse = (sq / (3 * counted.max(1)) as f64).sqrt();
    let scale = peak(reference, skip).max(RADIANCE_FLOOR * peak(reference_radiance, skip));
    FrameFigures {
        non_finite,
        unfilled,
        error: rmse / scale.max(f64::MIN_POSITIVE),
        scale,
    }
}

/// Mean absolute RGB difference between two frames, over the pixels `skip` does not flag.
pub fn mean_change(a: &Readback, b: &Readback, skip: &[bool]) -> f64 {
    let counted: Vec<usize> = (0..pixels(a).min(pixels(b)))
        .filter(|&p| !skipped(skip, p))
        .collect();
    let sum: f64 = counted
        .iter()
        .flat_map(|&p| rgb(a, p).iter().zip(rgb(b, p)))
        .map(|(x, y)| (f64::from(*x) - f64::from(*y)).abs())
        .sum();
    sum / (3 * counted.len().max(1)) as f64
}

/// Mean RGB value of a frame, over the pixels `skip` does not flag.
fn mean(a: &Readback, skip: &[bool]) -> f64 {
    let counted: Vec<usize> = (0..pixels(a)).filter(|&p| !skipped(skip, p)).collect();
    counted
        .iter()
        .flat_map(|&p| rgb(a, p))
        .map(|v| f64::from(*v))
        .sum::<f64>()
        / (3 * counted.len().max(1)) as f64
}

/// Relative resolution of the radiance the variant stores (f16, 2^-11): a change of the
/// recovered inscattering below it at the frame's radiance is rounding of the stored image.
pub const STORED_RESOLUTION: f64 = 1.0 / 2048.0;

/// The variant's frame-to-frame change over the brute force's between the same two scenes.
/// Changes below a floor count as the floor, so that a still reference does not divide by
/// zero: a thousandth of the reference's mean inscattering, or [`STORED_RESOLUTION`] of its
/// mean radiance (`reference_radiance`) where that is larger, since the variant's
/// inscattering is recovered from f16 radiance and cannot change by less than its rounding
/// (rays a few centimetres long in front of a lit surface). Pixels `skip` flags (the sun's
/// disc in either frame) count in neither.
pub fn temporal_ratio(
    variant: [&Readback; 2],
    reference: [&Readback; 2],
    reference_radiance: &Readback,
    skip: &[bool],
) -> f64 {
    let floor = (1e-3 * mean(reference[0], skip).abs())
        .max(STORED_RESOLUTION * mean(reference_radiance, skip).abs());
    let v = mean_change(variant[0], variant[1], skip).max(floor);
    let b = mean_change(reference[0], reference[1], skip).max(floor);
    if v == 0.0 && b == 0.0 {
        1.0
    } else {
        v / b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(values: &[[f32; 4]]) -> Readback {
        Readback {
            width: values.len() as u32,
            height: 1,
            layers: 1,
            channels: 4,
            data: values.iter().flatten().copied().collect(),
        }
    }

    #[test]
    fn counts_non_finite_and_unfilled_pixels() {
        let radiance = image(&[[1.0, 1.0, 1.0, 1.0], [f32::NAN, 0.0, 0.0, 1.0], [0.0; 4]]);
        let same = image(&[[0.5, 0.5, 0.5, 1.0]; 3]);
        let f = frame_figures(&radiance, &same, &same, &same, &[]);
        assert_eq!((f.non_finite, f.unfilled, f.error), (1, 1, 0.0));
    }

    #[test]
    fn error_is_rmse_over_the_reference_peak_or_the_radiance_floor() {
        // One of six channels off by 0.3 (rgb of two pixels): RMSE 0.3 / sqrt(6); peak 2.
        let reference = image(&[[1.0, 2.0, 0.0, 1.0], [0.0, 0.0, 0.0, 1.0]]);
        let variant = image(&[[1.0, 2.0, 0.0, 1.0], [0.3, 0.0, 0.0, 1.0]]);
        let f = frame_figures(&variant, &variant, &reference, &reference, &[]);
        let want = 0.3 / 6f64.sqrt() / 2.0;
        assert!((f.error - want).abs() < 1e-7, "{} vs {want}", f.error);
        assert_eq!(f.scale, 2.0);
        // Radiance peaking at 500: the scale is 5, not the inscattering's 2.
        let bright = image(&[[500.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 1.0]]);
        let f = frame_figures(&variant, &variant, &reference, &bright, &[]);
        assert_eq!(f.scale, 5.0);
        assert!((f.error - want * 2.0 / 5.0).abs() < 1e-7, "{}", f.error);
    }

    #[test]
    fn skipped_pixels_leave_the_error_its_scale_and_the_changes() {
        // A sun's disc at 1e5 in the reference's second pixel, drawn a little dimmer by the
        // variant: skipped, the error and the scale are the first pixel's alone.
        let reference = image(&[[1.0, 2.0, 0.0, 1.0], [1e5, 1e5, 1e5, 1.0]]);
        let variant = image(&[[1.3, 2.0, 0.0, 1.0], [9e4, 9e4, 9e4, 1.0]]);
        let skip = [false, true];
        let f = frame_figures(&variant, &variant, &reference, &reference, &skip);
        assert_eq!(f.scale, 2.0);
        let want = 0.3 / 3f64.sqrt() / 2.0;
        assert!((f.error - want).abs() < 1e-7, "{} vs {want}", f.error);
        // Counted, the disc is the scale and the error.
        let all = frame_figures(&variant, &variant, &reference, &reference, &[]);
        assert_eq!(all.scale, 1e5);
        assert!(all.error > 0.05, "{}", all.error);
        // A NaN in a skipped pixel still counts.
        let broken = image(&[[1.0, 2.0, 0.0, 1.0], [f32::NAN, 0.0, 0.0, 1.0]]);
        assert_eq!(
            frame_figures(&broken, &variant, &reference, &reference, &skip).non_finite,
            1
        );
        // The disc moving is no change of the shafts: the first pixel's 0.3 over the floor.
        let moved = image(&[[1.0, 2.0, 0.0, 1.0], [0.0, 0.0, 0.0, 1.0]]);
        let ratio = temporal_ratio(
            [&variant, &moved],
            [&reference, &reference],
            &reference,
            &skip,
        );
        let floor = (1e-3_f64 * 1.0).max(STORED_RESOLUTION * 1.0);
        assert!((ratio - 0.1 / floor).abs() < 1e-3, "{ratio}");
    }

    #[test]
    fn temporal_ratio_divides_the_changes() {
        let a = image(&[[1.0, 1.0, 1.0, 1.0]; 2]);
        let b = image(&[[1.2, 1.2, 1.2, 1.0]; 2]);
        let c = image(&[[1.1, 1.1, 1.1, 1.0]; 2]);
        let dark = image(&[[0.0, 0.0, 0.0, 1.0]; 2]);
        // Variant changes by 0.2, reference by 0.1.
        assert!((temporal_ratio([&a, &b], [&a, &c], &dark, &[]) - 2.0).abs() < 1e-6);
        // A still reference and a still variant: 1; a still reference alone: change / floor.
        assert_eq!(temporal_ratio([&a, &a], [&a, &a], &dark, &[]), 1.0);
        assert!((temporal_ratio([&a, &c], [&a, &a], &dark, &[]) - 0.1 / 1e-3).abs() < 1e-3);
    }

    #[test]
    fn changes_below_the_stored_radiance_resolution_are_not_flicker() {
        // Inscattering 1e-4 in front of radiance 1: the variant moves by 2e-4, under one f16
        // step of the radiance (2^-11), the reference by 1e-5.
        let radiance = image(&[[1.0, 1.0, 1.0, 1.0]; 2]);
        let v0 = image(&[[1e-4, 1e-4, 1e-4, 1.0]; 2]);
        let v1 = image(&[[3e-4, 3e-4, 3e-4, 1.0]; 2]);
        let r1 = image(&[[1.1e-4, 1.1e-4, 1.1e-4, 1.0]; 2]);
        assert_eq!(temporal_ratio([&v0, &v1], [&v0, &r1], &radiance, &[]), 1.0);
        // Over the resolution it counts: 2e-3 against the floor of 2^-11.
        let v2 = image(&[[2.1e-3, 2.1e-3, 2.1e-3, 1.0]; 2]);
        let want = 2e-3 / STORED_RESOLUTION;
        let got = temporal_ratio([&v0, &v2], [&v0, &r1], &radiance, &[]);
        assert!((got - want).abs() < 1e-3 * want, "{got} vs {want}");
    }
}
