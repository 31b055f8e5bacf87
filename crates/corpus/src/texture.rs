//! A procedural foliage texture: leaves as rotated ellipses on a transparent background,
//! RGBA8 encoded as PNG. Opaque texels (alpha 255) are leaf, transparent ones (alpha 0) are
//! holes; the colour is a pale tint the material's base colour multiplies.

use image::codecs::png::{CompressionType, FilterType, PngEncoder};
use image::{ExtendedColorType, ImageEncoder};
use std::f64::consts::TAU;

/// A leaf: centre and half axes in texels, turned by `angle` radians.
#[derive(Debug, Clone, Copy)]
struct Leaf {
    center: [f64; 2],
    half: [f64; 2],
    angle: f64,
    shade: f64,
}

/// A small deterministic generator (64-bit LCG, Knuth's constants), so the texture is the
/// same on every platform and with every dependency version.
struct Lcg(u64);

impl Lcg {
    /// The next number in [0, 1).
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// How far inside a leaf `p` is: below 1 inside, with the midrib darker.
fn inside(leaf: &Leaf, p: [f64; 2]) -> Option<f64> {
    let (s, c) = leaf.angle.sin_cos();
    let d = [p[0] - leaf.center[0], p[1] - leaf.center[1]];
    let along = (d[0] * c + d[1] * s) / leaf.half[0];
    let across = (-d[0] * s + d[1] * c) / leaf.half[1];
    // Pointed ends: the leaf narrows as 1 - along^2 instead of an ellipse's sqrt of it.
    let width = 1.0 - along * along;
    if width <= 0.0 || across.abs() >= width {
        return None;
    }
    let rib = if across.abs() < 0.08 { 0.8 } else { 1.0 };
    Some(leaf.shade * rib)
}

/// The RGBA8 texels of a `size` x `size` tile holding `leaves` leaves (the tile wraps: leaves
/// crossing an edge continue on the opposite one), seeded by `seed`.
pub fn foliage_rgba(size: u32, leaves: u32, seed: u64) -> Vec<u8> {
    let mut rng = Lcg(seed);
    let n = f64::from(size);
    let list: Vec<Leaf> = (0..leaves)
        .map(|_| {
            let length = n * (0.07 + 0.05 * rng.next());
            Leaf {
                center: [rng.next() * n, rng.next() * n],
                half: [length, length * (0.38 + 0.12 * rng.next())],
                angle: rng.next() * TAU,
                shade: 0.75 + 0.25 * rng.next(),
            }
        })
        .collect();
    let mut out = Vec::with_capacity((size * size * 4) as usize);
    for y in 0..size {
        for x in 0..size {
            let p = [f64::from(x) + 0.5, f64::from(y) + 0.5];
            // The last leaf drawn wins, tested at the nine wrapped copies of the texel.
            let shade = list.iter().rev().find_map(|leaf| {
                (-1..=1)
                    .flat_map(|i| (-1..=1).map(move |j| (i, j)))
                    .find_map(|(i, j)| {
                        inside(leaf, [p[0] + f64::from(i) * n, p[1] + f64::from(j) * n])
                    })
            });
            match shade {
                Some(s) => out.extend([s, s, 0.85 * s].map(|c| (c * 255.0).round() as u8)),
                None => out.extend([0, 0, 0]),
            }
            out.push(if shade.is_some() { 255 } else { 0 });
        }
    }
    out
}

/// The fraction of opaque texels of RGBA8 `texels`.
pub fn coverage(texels: &[u8]) -> f64 {
    let opaque = texels.chunks(4).filter(|t| t[3] == 255).count();
    opaque as f64 / (texels.len() / 4) as f64
}

/// `texels` (RGBA8, `size` x `size`) as a PNG file.
pub fn png(texels: &[u8], size: u32) -> Result<Vec<u8>, image::ImageError> {
    let mut bytes = Vec::new();
    PngEncoder::new_with_quality(&mut bytes, CompressionType::Best, FilterType::Adaptive)
        .write_image(texels, size, size, ExtendedColorType::Rgba8)?;
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tile_is_part_leaf_part_hole_and_reproducible() {
        let a = foliage_rgba(64, 80, 7);
        assert_eq!(a.len(), 64 * 64 * 4);
        let cover = coverage(&a);
        assert!(cover > 0.3 && cover < 0.9, "{cover}");
        assert_eq!(a, foliage_rgba(64, 80, 7));
        assert_ne!(a, foliage_rgba(64, 80, 8));
        let file = png(&a, 64).unwrap();
        let back = image::load_from_memory(&file).unwrap().to_rgba8();
        assert_eq!(back.into_raw(), a);
    }
}
