//! Image error against a reference: RMSE of the linear radiance, and on the tone-mapped
//! values the back buffer shows (Reinhard per channel, as `shaders/tonemap.wgsl`): PSNR, the
//! 99th percentile of the per-pixel error and the fraction of pixels off by more than 1/255.
//!
//! What each test checks:
//! - every test: identical images: RMSE 0, PSNR inf; 0 against 1: RMSE 1, PSNR 10 log10 4 = 6.0206 dB, p99
//!   0.5; p99 and the fraction over 1/255 of a known ramp (0.197, 196/200)

use epigraph_resources::Readback;
use serde::Serialize;

/// How far an image is from its reference.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ErrorMetrics {
    /// Root mean square difference of the linear RGB values.
    pub rmse: f64,
    /// 10 log10(1 / MSE) of the tone-mapped RGB values; infinite for identical images.
    pub psnr_db: f64,
    /// 99th percentile (nearest rank) of the per-pixel largest tone-mapped channel difference.
    pub p99: f64,
    /// Fraction of pixels whose largest tone-mapped channel difference exceeds 1/255.
    pub frac_over: f64,
}

/// The back buffer's tone curve.
pub fn reinhard(x: f64) -> f64 {
    let x = x.max(0.0);
    x / (1.0 + x)
}

/// Compares the RGB channels of `image` with `reference`; `None` when the sizes differ.
pub fn compare(image: &Readback, reference: &Readback) -> Option<ErrorMetrics> {
    let same = image.width == reference.width
        && image.height == reference.height
        && image.channels == reference.channels;
    if !same || image.channels < 3 {
        return None;
    }
    let c = image.channels as usize;
    let pixels = image.width as usize * image.height as usize;
    let (mut linear_sq, mut tone_sq) = (0.0, 0.0);
    let mut worst = Vec::with_capacity(pixels);
    for p in 0..pixels {
        let mut pixel_worst: f64 = 0.0;
        for k in 0..3 {
            let a = f64::from(image.data[p * c + k]);
            let b = f64::from(reference.data[p * c + k]);
            linear_sq += (a - b) * (a - b);
            let t = (reinhard(a) - reinhard(b)).abs();
            tone_sq += t * t;
            pixel_worst = pixel_worst.max(t);
        }
        worst.push(pixel_worst);
    }
    let n = (pixels * 3) as f64;
    worst.sort_by(f64::total_cmp);
    let rank = ((0.99 * pixels as f64).ceil() as usize).clamp(1, pixels.max(1)) - 1;
    Some(ErrorMetrics {
        rmse: (linear_sq / n).sqrt(),
        psnr_db: 10.0 * (n / tone_sq).log10(),
        p99: worst.get(rank).copied().unwrap_or(0.0),
        frac_over: worst.iter().filter(|&&e| e > 1.0 / 255.0).count() as f64 / pixels as f64,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(width: u32, height: u32, texel: impl Fn(usize) -> f32) -> Readback {
        let data = (0..(width * height) as usize)
            .flat_map(|p| {
                let v = texel(p);
                [v, v, v, 1.0]
            })
            .collect();
        Readback {
            width,
            height,
            layers: 1,
            channels: 4,
            data,
        }
    }

    #[test]
    fn identical_images_have_zero_error_and_infinite_psnr() {
        let a = image(8, 4, |p| p as f32 * 0.1);
        let m = compare(&a, &a).unwrap();
        assert_eq!((m.rmse, m.p99, m.frac_over), (0.0, 0.0, 0.0));
        assert_eq!(m.psnr_db, f64::INFINITY);
    }

    #[test]
    fn a_unit_offset_from_black_gives_the_exact_figures() {
        // Linear 0 -> 1 everywhere: RMSE 1; tone-mapped 0 -> 0.5: PSNR 10 log10(4).
        let m = compare(&image(8, 4, |_| 1.0), &image(8, 4, |_| 0.0)).unwrap();
        assert_eq!(m.rmse, 1.0);
        assert!(
            (m.psnr_db - 6.020_599_913_279_624).abs() < 1e-12,
            "{}",
            m.psnr_db
        );
        assert_eq!((m.p99, m.frac_over), (0.5, 1.0));
    }

    #[test]
    fn percentile_and_fraction_count_pixels() {
        // 200 pixels: pixel p is off by p / 1000 (tone-mapped, from 1 to 1 + p / 1000 linear
        // would not be exact, so offsets are taken around 0 where reinhard(x) = x / (1 + x)).
        let reference = image(200, 1, |_| 0.0);
        let offsets: Vec<f64> = (0..200).map(|p| p as f64 / 1000.0).collect();
        let a = image(200, 1, |p| (offsets[p] / (1.0 - offsets[p])) as f32);
        let m = compare(&a, &reference).unwrap();
        // Nearest rank: the 198th smallest of 0, 0.001, ..., 0.199.
        assert!((m.p99 - 0.197).abs() < 1e-6, "{}", m.p99);
        // Over 1/255 = 0.00392: offsets 0.004 .. 0.199, 196 of 200 pixels.
        assert_eq!(m.frac_over, 196.0 / 200.0);
        assert_eq!(compare(&a, &image(100, 2, |_| 0.0)), None);
    }
}
