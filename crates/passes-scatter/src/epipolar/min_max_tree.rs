//! 1D min/max binary trees, one row of R texels per slice: level l (step 2^l samples) sits at
//! x-offset R * (1 - 2^(1-l)) with width R / 2^l, up to the maximum step. A level-1 node holds
//! the min and max clearance 1 - depth of the eight shadow-map depths the 2x2 PCF footprints
//! of its two samples touch, so the tree bounds exactly what the PCF samples see. Clearance,
//! not depth: perspective depth crowds below 1 where f16 steps are 2^-11, and the f16
//! rounding would make the bounds too loose to decide most nodes of a spot light's rays.

use super::f16_bounds::{pack_min_max, unpack_min_max};
use super::EpipolarError;
use glam::Vec2;

/// Largest R the levels kernel holds: level 2 (R / 4 nodes) in workgroup memory.
pub const MAX_TREE_RESOLUTION: u32 = 8192;

/// Row width and depth of the trees.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TreeLayout {
    /// Samples per slice at the finest level (R).
    pub resolution: u32,
    /// Largest step; levels 1..=log2(max_step) are built.
    pub max_step: u32,
}

impl TreeLayout {
    /// Checks that both sizes are powers of two and the coarsest level fits.
    pub fn new(resolution: u32, max_step: u32) -> Result<Self, EpipolarError> {
        for (what, value) in [("resolution", resolution), ("max_step", max_step)] {
            if value < 2 || !value.is_power_of_two() {
                return Err(EpipolarError::TreeSize { what, value });
            }
        }
        if resolution > MAX_TREE_RESOLUTION {
            return Err(EpipolarError::TreeResolution {
                resolution,
                max: MAX_TREE_RESOLUTION,
            });
        }
        if max_step > resolution {
            return Err(EpipolarError::TreeStep {
                max_step,
                resolution,
            });
        }
        Ok(TreeLayout {
            resolution,
            max_step,
        })
    }

    /// Number of stored levels (level 1 is the finest).
    pub fn levels(&self) -> u32 {
        self.max_step.trailing_zeros()
    }

    /// First texel of `level` in the row.
    pub fn offset(&self, level: u32) -> u32 {
        self.resolution - (self.resolution >> (level - 1))
    }

    /// Nodes of `level`.
    pub fn width(&self, level: u32) -> u32 {
        self.resolution >> level
    }
}

/// Shadow-map UV of sample `k` of a slice, from its `slice_uv` texel (origin, step), in f32 as
/// the kernels compute it.
pub fn sample_uv(slice_uv: [f32; 4], k: u32) -> Vec2 {
    Vec2::new(slice_uv[0], slice_uv[1]) + Vec2::new(slice_uv[2], slice_uv[3]) * k as f32
}

/// Depth the shadow comparison reads outside the map (an opaque-white border: lit).
pub const BORDER_DEPTH: f32 = 1.0;

/// The 2x2 footprint of a bilinear lookup at `uv`: its first texel and the bilinear weights
/// of texels (x0, y0), (x1, y0), (x0, y1), (x1, y1).
fn footprint(size: u32, uv: Vec2) -> ((i64, i64), [f32; 4]) {
    let t = uv * size as f32 - Vec2::splat(0.5);
    let t0 = t.floor();
    let f = t - t0;
    let weights = [
        (1.0 - f.x) * (1.0 - f.y),
        f.x * (1.0 - f.y),
        (1.0 - f.x) * f.y,
        f.x * f.y,
    ];
    ((t0.x as i64, t0.y as i64), weights)
}

const CORNERS: [(i64, i64); 4] = [(0, 0), (1, 0), (0, 1), (1, 1)];

/// The four depths a 2x2 PCF at `uv` compares against, [`BORDER_DEPTH`] outside the map,
/// with their bilinear weights.
pub fn pcf_footprint(shadow: &[f32], size: u32, uv: Vec2) -> ([f32; 4], [f32; 4]) {
    let ((x0, y0), weights) = footprint(size, uv);
    let n = size as i64;
    let depths = CORNERS.map(|(dx, dy)| {
        let (x, y) = (x0 + dx, y0 + dy);
        if (0..n).contains(&x) && (0..n).contains(&y) {
            shadow[(y * n + x) as usize]
        } else {
            BORDER_DEPTH
        }
    });
    (depths, weights)
}

/// What the tree kernel reads for one sample: the four depths a clamp-to-edge gather returns,
/// plus [`BORDER_DEPTH`] when the footprint reaches outside the map (a superset of what the
/// PCF compares against, so the bounds stay conservative).
pub fn gathered_depths(shadow: &[f32], size: u32, uv: Vec2) -> Vec<f32> {
    let ((x0, y0), _) = footprint(size, uv);
    let n = size as i64;
    let mut out: Vec<f32> = CORNERS
        .iter()
        .map(|(dx, dy)| {
            let x = (x0 + dx).clamp(0, n - 1);
            let y = (y0 + dy).clamp(0, n - 1);
            shadow[(y * n + x) as usize]
        })
        .collect();
    if x0 < 0 || y0 < 0 || x0 + 1 > n - 1 || y0 + 1 > n - 1 {
        out.push(BORDER_DEPTH);
    }
    out
}

/// PCF visibility of a point at light-space depth `depth` over a footprint: the weight of
/// the texels it is not behind.
pub fn pcf(depths: &[f32; 4], weights: &[f32; 4], depth: f32) -> f32 {
    (0..4)
        .filter(|&i| depth <= depths[i])
        .map(|i| weights[i])
        .sum()
}

/// What the trees bound: 1 - depth, in f32 as the kernels compute it (monotone, so a ray
/// whose clearance exceeds every texel's is in front of every texel).
pub fn clearance(depth: f32) -> f32 {
    1.0 - depth
}

/// Combines two children: min of mins, max of maxes (exact: both are f16 already).
pub fn combine(a: u32, b: u32) -> u32 {
    let (a_min, a_max) = unpack_min_max(a);
    let (b_min, b_max) = unpack_min_max(b);
    pack_min_max(a_min.min(b_min), a_max.max(b_max))
}

/// The full row of one slice's tree (R texels; texels past the coarsest level are 0).
pub fn slice_tree(shadow: &[f32], size: u32, slice_uv: [f32; 4], layout: &TreeLayout) -> Vec<u32> {
    let mut row = vec![0u32; layout.resolution as usize];
    for i in 0..layout.width(1) {
        let mut all = gathered_depths(shadow, size, sample_uv(slice_uv, 2 * i));
        all.extend(gathered_depths(
            shadow,
            size,
            sample_uv(slice_uv, 2 * i + 1),
        ));
        let clearance = all.iter().map(|&d| clearance(d));
        let lo = clearance.clone().fold(f32::INFINITY, f32::min);
        let hi = clearance.fold(f32::NEG_INFINITY, f32::max);
        row[i as usize] = pack_min_max(lo, hi);
    }
    build_levels(&mut row, layout);
    row
}

/// Fills levels 2..=log2(max_step) of a row whose level 1 is in place.
pub fn build_levels(row: &mut [u32], layout: &TreeLayout) {
    for level in 2..=layout.levels() {
        let (src, dst) = (layout.offset(level - 1), layout.offset(level));
        for i in 0..layout.width(level) {
            let a = row[(src + 2 * i) as usize];
            let b = row[(src + 2 * i + 1) as usize];
            row[(dst + i) as usize] = combine(a, b);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levels_pack_into_one_row() {
        let l = TreeLayout::new(64, 16).unwrap();
        assert_eq!(l.levels(), 4);
        let spans: Vec<(u32, u32)> = (1..=4).map(|v| (l.offset(v), l.width(v))).collect();
        assert_eq!(spans, vec![(0, 32), (32, 16), (48, 8), (56, 4)]);
        assert_eq!(
            TreeLayout::new(64, 128),
            Err(EpipolarError::TreeStep {
                max_step: 128,
                resolution: 64
            })
        );
        assert_eq!(
            TreeLayout::new(48, 4).unwrap_err().to_string(),
            "min/max resolution = 48: expected a power of two >= 2"
        );
        assert_eq!(
            TreeLayout::new(16384, 512).unwrap_err().to_string(),
            "min/max resolution = 16384 exceeds 8192, what the levels kernel holds in \
             workgroup memory"
        );
    }

    #[test]
    fn first_level_covers_both_pcf_footprints() {
        // 8 x 8 map, depth = (x + 10 y) / 100; slice along row 3 from the left edge.
        let size = 8;
        let shadow: Vec<f32> = (0..64)
            .map(|i| ((i % 8) + 10 * (i / 8)) as f32 / 100.0)
            .collect();
        // Sample k at texel-space (0.75 + k, 3.25): footprint columns k, k+1; rows 2, 3.
        // Bounds are within one f16 step (2^-12 below 0.5) of the exact depths.
        let uv = [0.75 / 8.0, 3.25 / 8.0, 1.0 / 8.0, 0.0];
        let layout = TreeLayout::new(8, 4).unwrap();
        let row = slice_tree(&shadow, size, uv, &layout);
        // Node 1: samples 2 and 3 read columns 2..=4 of rows 2..=3: depths 0.22 to 0.34,
        // clearance 0.66 to 0.78 (f16 steps of 2^-11 there).
        let (lo, hi) = unpack_min_max(row[1]);
        assert!(lo <= 0.66 && 0.66 - lo < 4.9e-4, "{lo}");
        assert!(hi >= 0.78 && hi - 0.78 < 4.9e-4, "{hi}");
        // Level 2 node 0 (offset 4) spans samples 0..4: columns 0..=4, depths 0.20 to 0.34.
        let (lo, hi) = unpack_min_max(row[4]);
        assert!(lo <= 0.66 && 0.66 - lo < 4.9e-4, "{lo}");
        assert!(hi >= 0.80 && hi - 0.80 < 4.9e-4, "{hi}");
        // Node 3 of level 1: sample 7 reaches column 8, outside the map: the border's depth
        // 1.0 is clearance 0; the nearest depth 0.26 is 0.74.
        let (lo, hi) = unpack_min_max(row[3]);
        assert_eq!(lo, 0.0);
        assert!(hi >= 0.74 && hi - 0.74 < 4.9e-4, "{hi}");
    }
}
