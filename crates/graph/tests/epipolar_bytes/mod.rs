//! The bytes of each sized resource of `graphs/epipolar.ron`, worked out by hand from its
//! extents and formats: one table for every test of the compiler's memory figures.

use epigraph_graph::plan::Plan;

/// The extents `epipolar.ron` sizes its resources by.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Extents {
    /// Screen width W.
    pub w: u64,
    /// Screen height H.
    pub h: u64,
    /// Epipolar slices S.
    pub slices: u64,
    /// Samples per slice N.
    pub samples: u64,
    /// Finest min/max level R.
    pub minmax: u64,
    /// Point-light table side.
    pub table: u64,
}

impl Extents {
    /// The extents a compiled plan resolved its parameters to.
    pub fn of(plan: &Plan) -> Extents {
        let p = |name: &str| plan.params[name] as u64;
        Extents {
            w: p("screen.w"),
            h: p("screen.h"),
            slices: p("slices"),
            samples: p("samples"),
            minmax: p("minmax_res"),
            table: p("table.size"),
        }
    }
}

/// The textures with their bytes: rgba16float 8, r32float 4, rgba32float 16, rg32float 8 and
/// r32uint 4 bytes a texel. The point-light table is an import of `epipolar.ron`.
pub fn texture_bytes(e: Extents) -> Vec<(&'static str, u64)> {
    let Extents {
        w,
        h,
        slices: s,
        samples: n,
        minmax: r,
        table: t,
    } = e;
    vec![
        ("scattered", w * h * 8),
        ("camera_z", w * h * 4),
        ("point_light_table", t * t * 16),
        ("slice_end_points", s * 16),
        ("coordinates", n * s * 8),
        ("epipolar_z", n * s * 4),
        ("interpolation_source", n * s * 4),
        ("slice_uv", s * 16),
        ("min_max_tree_a", r * s * 4),
        ("min_max_tree_b", r * s * 4),
        ("initial_inscatter", n * s * 8),
        ("interpolated_inscatter", n * s * 8),
    ]
}

/// The arena buffers with their declared bytes.
pub fn buffer_bytes(e: Extents) -> Vec<(&'static str, u64)> {
    let (w, h, s, n) = (e.w, e.h, e.slices, e.samples);
    vec![
        ("march_args", 16),
        ("march_count", 4),
        ("march_list", n * s * 4),
        ("fixup_args", 16),
        ("fixup_count", 4),
        ("fixup_list", w * h * 4),
    ]
}

/// The arena once aliased: arguments at 0, count at 256 and list at 512 for the march; the
/// fix-up phase reuses those offsets, so 512 + the larger list.
pub fn aliased_arena_bytes(e: Extents) -> u64 {
    512 + (e.samples * e.slices * 4).max(e.w * e.h * 4)
}

/// The entries of `table` other than `left_out`.
pub fn without(table: Vec<(&'static str, u64)>, left_out: &[&str]) -> Vec<(&'static str, u64)> {
    table
        .into_iter()
        .filter(|(name, _)| !left_out.contains(name))
        .collect()
}

/// The sum of a table's bytes.
pub fn total(table: &[(&str, u64)]) -> u64 {
    table.iter().map(|r| r.1).sum()
}
