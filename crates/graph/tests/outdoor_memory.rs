//! The outdoor epipolar passes' memory (graphs/epipolar_outdoor.ron) at each of the GPU Pro 5
//! chapter's profiles, against its table: 160 / 56 / 28 MB at 2560 x 1600 and 60 / 18 / 7
//! MB at 1280 x 720, in MiB and rounded to the MB as the table rounds them, with the
//! accounting written out byte for byte (docs/outdoor.md, memory).

use epigraph_graph::accounting::Accounting;
use epigraph_graph::plan::Plan;
use epigraph_graph::{load_and_compile, ParamSet};
use std::path::{Path, PathBuf};

const MIB: f64 = (1u64 << 20) as f64;

/// The six rows: profile, screen, the chapter's MB.
const ROWS: [(&str, [u32; 2], f64); 6] = [
    ("outdoor_high_quality", [2560, 1600], 160.0),
    ("outdoor_balanced", [2560, 1600], 56.0),
    ("outdoor_high_performance", [2560, 1600], 28.0),
    ("outdoor_hd_high_quality", [1280, 720], 60.0),
    ("outdoor_hd_balanced", [1280, 720], 18.0),
    ("outdoor_hd_high_performance", [1280, 720], 7.0),
];

/// The textures and buffer with one element per epipolar sample, and their bytes each:
/// 40 in all (the chapter's stencil of ray-marching samples is the march list here).
const PER_SAMPLE: [(&str, u64); 7] = [
    ("coordinates", 8),
    ("epipolar_z", 4),
    ("interpolation_source", 4),
    ("march_list", 4),
    ("initial_inscatter", 8),
    ("interpolated_inscatter", 8),
    ("epipolar_extinction", 4),
];

fn root(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel)
}

fn plan_of(profile: &str, screen: [u32; 2]) -> Plan {
    let set = ParamSet::profile(&root("graphs/profiles.ron"), profile)
        .unwrap_or_else(|e| panic!("{e}"))
        .with("screen.w", f64::from(screen[0]))
        .with("screen.h", f64::from(screen[1]));
    load_and_compile(&root("graphs/epipolar_outdoor.ron"), &set)
        .unwrap_or_else(|e| panic!("{profile}:\n{e}"))
}

fn param(plan: &Plan, name: &str) -> u64 {
    plan.params[name] as u64
}

fn bytes_of(plan: &Plan, name: &str) -> u64 {
    plan.resource(name)
        .unwrap_or_else(|| panic!("no resource `{name}`"))
        .bytes
}

#[test]
fn the_chapters_six_profiles_take_the_memory_of_its_table() {
    for (profile, screen, published) in ROWS {
        let plan = plan_of(profile, screen);
        let (s, n) = (param(&plan, "slices"), param(&plan, "samples"));
        let (r, c, first) = (
            param(&plan, "minmax_res"),
            param(&plan, "cascades"),
            param(&plan, "cascade.first"),
        );
        let marched = c - first;
        for (name, bytes) in PER_SAMPLE {
            assert_eq!(bytes_of(&plan, name), bytes * s * n, "{profile}: {name}");
        }
        assert_eq!(
            bytes_of(&plan, "min_max_tree_b"),
            4 * r * s * marched,
            "{profile}"
        );
        assert_eq!(bytes_of(&plan, "slice_end_points"), 16 * s, "{profile}");
        assert_eq!(
            bytes_of(&plan, "slice_uv_cascades"),
            16 * s * marched,
            "{profile}"
        );
        let chapter = 40 * s * n + 4 * r * s * marched;
        let small = 16 * s * (1 + marched) + 40;
        let counted = Accounting::outdoor_chapter().technique(&plan);
        assert_eq!(counted.requested_bytes, chapter + small, "{profile}");
        // The table's MB are MiB: the per-sample and tree bytes are its figure exactly, and
        // the slices' 16 bytes (at most 0.19 MiB) vanish in its rounding.
        assert_eq!(chapter as f64 / MIB, published, "{profile}");
        let mib = counted.requested_bytes as f64 / MIB;
        assert_eq!(mib.round(), published, "{profile}: {mib} MiB");
        // Left out: the fix-up list (4 bytes a pixel) and the cascaded map (4 bytes a texel).
        let (w, h) = (u64::from(screen[0]), u64::from(screen[1]));
        assert_eq!(bytes_of(&plan, "fixup_list"), 4 * w * h, "{profile}");
        let size = param(&plan, "shadow.size");
        assert_eq!(
            bytes_of(&plan, "cascade_shadow"),
            4 * size * size * c,
            "{profile}"
        );
        println!(
            "{profile:<28} {}x{}: {s} x {n} samples, {size}^2 x {c} (first {first}): {:.3} MiB \
             counted ({published} in the table), aliased {:.3} MiB",
            screen[0],
            screen[1],
            mib,
            counted.allocated_bytes as f64 / MIB
        );
    }
}

#[test]
fn a_first_cascade_past_the_last_leaves_no_layer_and_says_where() {
    let set = ParamSet::default()
        .with("cascades", 4.0)
        .with("cascade.first", 4.0);
    let err = load_and_compile(&root("graphs/epipolar_outdoor.ron"), &set)
        .expect_err("no cascade left to march");
    // The first error is at the slices' lines' height, the first extent of the marched count.
    let src = std::fs::read_to_string(root("graphs/epipolar_outdoor.ron")).expect("graph");
    let (line, text) = src
        .lines()
        .enumerate()
        .find(|(_, l)| l.contains("height: \"cascades - cascade.first\""))
        .expect("the lines' height");
    // The expression's own first character.
    let column = text.find("cascades - cascade.first").expect("expression") as u32 + 1;
    let first = &err.list()[0];
    assert_eq!(
        (first.location.line, first.location.column),
        (line as u32 + 1, column)
    );
    assert_eq!(
        first.message,
        "height of `slice_uv_cascades` `cascades - cascade.first` gives 0: expected at least 1"
    );
}
