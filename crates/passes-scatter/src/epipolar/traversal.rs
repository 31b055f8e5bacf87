//! Min/max tree traversal along one slice, as `march_core.wgsl` walks it: the visibility of
//! each section of a ray, found with the tree or by visiting every slice sample. Because a
//! node bounds every depth its samples' PCF footprints read, a section the tree calls lit
//! has PCF = 1 at every sample and a shadowed one PCF = 0: both walks agree exactly.

use super::f16_bounds::unpack_min_max;
use super::min_max_tree::{clearance, TreeLayout};

/// A ray's extent along a slice (sample coordinates k) and its light-space depth at both
/// ends (depth is linear in k).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RaySpan {
    /// Where the ray enters the light's frustum, in slice samples.
    pub k_a: f32,
    /// Where it leaves.
    pub k_b: f32,
    /// Light NDC depth at `k_a`.
    pub depth_a: f32,
    /// Light NDC depth at `k_b`.
    pub depth_b: f32,
}

impl RaySpan {
    /// Depth of the ray at slice sample `k`.
    pub fn depth_at(&self, k: f32) -> f32 {
        let t = (k - self.k_a) / (self.k_b - self.k_a);
        self.depth_a + (self.depth_b - self.depth_a) * t
    }
}

/// A run of samples [first, first + len) with one visibility; sample k stands for the ray
/// between slice coordinates k - 1/2 and k + 1/2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// First sample.
    pub first: i64,
    /// Number of samples.
    pub len: i64,
    /// Visibility (1 lit, 0 shadowed, PCF in between).
    pub visibility: f32,
}

/// The coarsest level the walk may take at sample `k`: `k` aligned to it, its 2^level
/// samples inside the ray's (`k + 2^level - 1 <= last`) and the row's (`k + 2^level <= r`).
pub fn walk_level(k: i64, last: i64, r: i64, levels: u32) -> u32 {
    let room = (last - k + 1).min(r - k);
    if k < 0 || room <= 0 {
        return 0;
    }
    let fits = 63 - room.leading_zeros();
    let aligned = if k > 0 { k.trailing_zeros() } else { levels };
    levels.min(fits).min(aligned)
}

/// The tree walk: take the coarsest aligned node, skip nodes the ray's end clearances are
/// wholly above (in front of every depth: lit, when `skip_lit`) or below (shadowed),
/// descend otherwise, one PCF sample at the finest level. Returns the sections and the
/// number of loop iterations.
pub fn tree_sections(
    row: &[u32],
    layout: &TreeLayout,
    span: &RaySpan,
    skip_lit: bool,
    pcf: impl Fn(i64, f32) -> f32,
) -> (Vec<Section>, usize) {
    let r = layout.resolution as i64;
    let levels = layout.levels();
    // Sample k stands for the section [k - 1/2, k + 1/2] (the midpoint rule).
    let last = (span.k_b + 0.5).floor() as i64;
    let mut k = (span.k_a + 0.5).floor() as i64;
    let mut level = walk_level(k, last, r, levels);
    let mut out = Vec::new();
    let mut iterations = 0;
    while k <= last && iterations < 4 * r as usize + 64 {
        iterations += 1;
        let len = 1i64 << level;
        let visibility = if level > 0 {
            let index = layout.offset(level) as i64 + (k >> level);
            let (lo, hi) = unpack_min_max(row[index as usize]);
            let c0 = clearance(span.depth_at(k as f32));
            let c1 = clearance(span.depth_at((k + len - 1) as f32));
            // Strict: equal clearances may come from unequal depths.
            if skip_lit && c0.min(c1) > hi {
                1.0
            } else if c0.max(c1) < lo {
                0.0
            } else {
                level -= 1;
                continue;
            }
        } else {
            pcf(k, span.depth_at(k as f32))
        };
        out.push(Section {
            first: k,
            len,
            visibility,
        });
        k += len;
        level = walk_level(k, last, r, levels);
    }
    (out, iterations)
}

/// Every slice sample the ray covers, one PCF each.
pub fn plain_sections(span: &RaySpan, pcf: impl Fn(i64, f32) -> f32) -> Vec<Section> {
    let first = (span.k_a + 0.5).floor() as i64;
    let last = (span.k_b + 0.5).floor() as i64;
    (first..=last)
        .map(|k| Section {
            first: k,
            len: 1,
            visibility: pcf(k, span.depth_at(k as f32)),
        })
        .collect()
}

/// Per-sample visibility of a list of sections.
pub fn per_sample(sections: &[Section]) -> Vec<(i64, f32)> {
    sections
        .iter()
        .flat_map(|s| (s.first..s.first + s.len).map(move |k| (k, s.visibility)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::epipolar::min_max_tree::{pcf, pcf_footprint, sample_uv, slice_tree};

    const SIZE: u32 = 64;

    /// A far background (depth 1) with two occluder blocks at depths 0.3 and 0.55.
    fn shadow_map() -> Vec<f32> {
        (0..SIZE * SIZE)
            .map(|i| {
                let (x, y) = (i % SIZE, i / SIZE);
                if (20..28).contains(&x) && (10..50).contains(&y) {
                    0.3
                } else if (40..44).contains(&x) {
                    0.55
                } else {
                    1.0
                }
            })
            .collect()
    }

    #[test]
    fn tree_walk_sees_exactly_what_every_sample_sees() {
        let shadow = shadow_map();
        let layout = TreeLayout::new(64, 16).unwrap();
        // A slice leaving (2.3, 30.2) texels at a shallow angle, one texel along x per step.
        let slice = [2.3 / 64.0, 30.2 / 64.0, 1.0 / 64.0, 0.21 / 64.0];
        let row = slice_tree(&shadow, SIZE, slice, &layout);
        let pcf_at = |k: i64, depth: f32| {
            let (d, w) = pcf_footprint(&shadow, SIZE, sample_uv(slice, k.max(0) as u32));
            pcf(&d, &w, depth)
        };
        let mut total_tree = 0;
        let mut total_plain = 0;
        let mut mixed = 0;
        for (k_a, k_b, depth_a, depth_b) in [
            (0.0, 60.7, 0.1, 0.9),
            (3.4, 58.2, 0.6, 0.2),
            (10.9, 11.3, 0.5, 0.5),
            (0.0, 63.9, 0.45, 0.45),
            (17.5, 47.0, 0.95, 0.05),
        ] {
            let span = RaySpan {
                k_a,
                k_b,
                depth_a,
                depth_b,
            };
            let (tree, iterations) = tree_sections(&row, &layout, &span, true, pcf_at);
            let plain = plain_sections(&span, pcf_at);
            assert_eq!(per_sample(&tree), per_sample(&plain), "ray {span:?}");
            mixed += plain
                .iter()
                .filter(|s| s.visibility > 0.0 && s.visibility < 1.0)
                .count();
            total_tree += iterations;
            total_plain += plain.len();
        }
        // The walks really cross shadow edges (PCF between 0 and 1 somewhere) ...
        assert!(mixed >= 4, "{mixed} partly lit samples");
        // ... and the tree needs far fewer steps: 214 samples (62 + 56 + 1 + 65 + 30) in 88
        // iterations.
        assert_eq!((total_plain, total_tree), (214, 88));
    }

    #[test]
    fn stained_glass_walk_steps_through_lit_nodes() {
        let shadow = vec![1.0; (SIZE * SIZE) as usize];
        let layout = TreeLayout::new(64, 16).unwrap();
        let slice = [0.5 / 64.0, 0.5 / 64.0, 1.0 / 64.0, 0.0];
        let row = slice_tree(&shadow, SIZE, slice, &layout);
        let span = RaySpan {
            k_a: 0.0,
            k_b: 63.4,
            depth_a: 0.2,
            depth_b: 0.8,
        };
        let lit = |_: i64, _: f32| 1.0;
        let (skip, n_skip) = tree_sections(&row, &layout, &span, true, lit);
        let (walk, n_walk) = tree_sections(&row, &layout, &span, false, lit);
        assert_eq!(per_sample(&skip), per_sample(&walk));
        // Four nodes of 16 when lit nodes may be skipped; every sample (after descending
        // once per level at the start) when they may not.
        assert_eq!(n_skip, 4);
        assert!(n_walk >= 64, "{n_walk}");
    }

    #[test]
    fn walk_takes_the_coarsest_aligned_node_that_fits() {
        // (k, last, r, levels) -> level: alignment, the ray's end, the row's end, the depth.
        let cases = [
            ((0, 100, 128, 4), 4),
            ((8, 100, 128, 4), 3),
            ((12, 100, 128, 4), 2),
            ((16, 18, 128, 4), 1),
            ((16, 16, 128, 4), 0),
            ((96, 200, 128, 6), 5),
            ((-3, 100, 128, 4), 0),
            ((130, 140, 128, 4), 0),
        ];
        for ((k, last, r, levels), want) in cases {
            assert_eq!(walk_level(k, last, r, levels), want, "k {k} last {last}");
        }
    }

    #[test]
    fn zero_length_ray_ends_at_once() {
        let layout = TreeLayout::new(64, 16).unwrap();
        let row = vec![0u32; 64];
        let span = RaySpan {
            k_a: 5.0,
            k_b: 5.0,
            depth_a: 0.5,
            depth_b: 0.5,
        };
        let (s, n) = tree_sections(&row, &layout, &span, true, |_, _| 1.0);
        assert_eq!((s.len(), n), (1, 1));
    }
}
