//! One test per device limit: the figure over it is reported, with its exact message, at the
//! expression that produced it.

mod common;

use common::pos;
use epigraph_graph::{compile_with, load_str, Errors, Limits, ParamSet};
use std::path::Path;

const GRAPH: &str = r#"(
    version: 1,
    params: { "w": 64, "h": 32, "n": 256, "d": 8, "l": 4, "gx": 2 },
    textures: [
        (name: "img", format: "rgba8unorm", width: "w", height: "h"),
        (name: "vol", format: "r32float", dimension: D3, width: 8, height: 8, depth: "d"),
        (name: "arr", format: "r32float", width: 4, height: 4, layers: "l"),
    ],
    buffers: [(name: "list", size: "n * 4"), (name: "args", size: 16)],
    exports: ["img"],
    passes: [
        (name: "fill", kind: Compute(dispatch: Groups("gx", 1, 1)), shader: "s.wgsl", entry: "fill",
         uses: [StorageWrite("list"), StorageWrite("args"), StorageWrite("vol"), StorageWrite("arr")]),
        (name: "draw", kind: Compute(dispatch: Threads("w", "h", 1)), shader: "s.wgsl", entry: "draw",
         uses: [StorageRead("list"), StorageRead("args"), Sampled("vol"), Sampled("arr"), StorageWrite("img")]),
    ],
)"#;

/// 1-based line and column of the expression inside the first quoted `needle`.
fn expr(src: &str, needle: &str) -> (u32, u32) {
    let (line, column) = pos(src, needle);
    (line, column + 1)
}

fn compiles(src: &str, params: &ParamSet, limits: &Limits) -> Result<(), Errors> {
    let desc = load_str(Path::new("t.ron"), src)?;
    compile_with(&desc, params, limits).map(|_| ())
}

/// Exactly one error, at `at`, whose message is `message`.
fn assert_one(src: &str, params: &ParamSet, limits: &Limits, at: (u32, u32), message: &str) {
    let errors = match compiles(src, params, limits) {
        Ok(()) => panic!("expected an error, the graph compiled"),
        Err(e) => e,
    };
    let found: Vec<_> = errors.list().iter().collect();
    assert_eq!(found.len(), 1, "{errors}");
    let e = found[0];
    assert_eq!(e.location.file, Path::new("t.ron"));
    assert_eq!((e.location.line, e.location.column), at, "{errors}");
    assert_eq!(e.message, message);
}

fn graph() -> String {
    GRAPH.to_owned()
}

const DEPTH: &str = r#"(
    version: 1,
    textures: [(name: "z", format: "depth32float", width: 8, height: 8)],
    exports: ["z"],
    passes: [
        (name: "clear", kind: Fullscreen, shader: "s.wgsl", entry: "clear",
         uses: [Depth("z", Clear(-1), ReadWrite)]),
    ],
)"#;

#[test]
fn the_test_graph_fits_the_default_limits() {
    compiles(&graph(), &ParamSet::default(), &Limits::default()).unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn default_limits_are_wgpus() {
    let l = Limits::default();
    assert_eq!(l.max_texture_dimension_2d, 8192);
    assert_eq!(l.max_texture_dimension_3d, 2048);
    assert_eq!(l.max_texture_array_layers, 256);
    assert_eq!(l.max_compute_workgroups_per_dimension, 65535);
    assert_eq!(l.max_compute_workgroup_size, [256, 256, 64]);
    assert_eq!(l.max_storage_buffer_binding_size, 128 << 20);
    assert_eq!(l.max_uniform_buffer_binding_size, 64 << 10);
    assert_eq!(l.max_buffer_size, 256 << 20);
    assert_eq!(l.budget_bytes, None);
}

#[test]
fn texture_width_over_the_2d_limit() {
    let src = graph();
    assert_one(
        &src,
        &ParamSet::default().with("w", 8193.0),
        &Limits::default(),
        expr(&src, "\"w\", height: \"h\""),
        "width of `img` `w` gives 8193: over the device's max_texture_dimension_2d 8192",
    );
}

#[test]
fn texture_height_over_the_2d_limit() {
    let src = graph();
    let limits = Limits {
        max_texture_dimension_2d: 16,
        ..Limits::default()
    };
    let set = ParamSet::default().with("w", 16.0);
    assert_one(
        &src,
        &set,
        &limits,
        expr(&src, "\"h\"),"),
        "height of `img` `h` gives 32: over the device's max_texture_dimension_2d 16",
    );
}

#[test]
fn texture_depth_over_the_3d_limit() {
    let src = graph();
    assert_one(
        &src,
        &ParamSet::default().with("d", 2049.0),
        &Limits::default(),
        expr(&src, "\"d\"),"),
        "depth of `vol` `d` gives 2049: over the device's max_texture_dimension_3d 2048",
    );
}

#[test]
fn texture_layers_over_the_array_limit() {
    let src = graph();
    assert_one(
        &src,
        &ParamSet::default().with("l", 257.0),
        &Limits::default(),
        expr(&src, "\"l\"),"),
        "layers of `arr` `l` gives 257: over the device's max_texture_array_layers 256",
    );
}

#[test]
fn workgroups_over_the_dispatch_limit() {
    let src = graph();
    assert_one(
        &src,
        &ParamSet::default().with("gx", 65536.0),
        &Limits::default(),
        expr(&src, "\"gx\", 1, 1"),
        "dispatch x `gx` gives 65536 workgroups: over the device's \
         max_compute_workgroups_per_dimension 65535",
    );
}

#[test]
fn threads_need_more_workgroups_than_the_dispatch_limit() {
    let src = graph();
    let limits = Limits {
        max_compute_workgroups_per_dimension: 4,
        ..Limits::default()
    };
    // 64 threads fit 4 groups of 256 along x; 32 rows need 32 groups of at most 256 along y
    // only when the y workgroup is 1 wide.
    let limits = Limits {
        max_compute_workgroup_size: [256, 1, 64],
        ..limits
    };
    assert_one(
        &src,
        &ParamSet::default(),
        &limits,
        expr(&src, "\"h\", 1)"),
        "dispatch y `h` gives 32 threads: at least 32 workgroups of at most 1 \
         (max_compute_workgroup_size_y), over the device's max_compute_workgroups_per_dimension 4",
    );
}

#[test]
fn buffer_over_the_buffer_limit() {
    let src = graph();
    assert_one(
        &src,
        &ParamSet::default().with("n", (64 << 20) as f64 + 1.0),
        &Limits::default(),
        expr(&src, "\"n * 4\""),
        "size of `list` `n * 4` gives 268435460 bytes: over the device's max_buffer_size 268435456",
    );
}

#[test]
fn storage_binding_over_the_binding_limit() {
    let src = graph();
    let limits = Limits {
        max_storage_buffer_binding_size: 1023,
        ..Limits::default()
    };
    assert_one(
        &src,
        &ParamSet::default(),
        &limits,
        expr(&src, "\"n * 4\""),
        "`list` is 1024 bytes and bound as storage: over the device's \
         max_storage_buffer_binding_size 1023",
    );
}

#[test]
fn arena_over_the_buffer_limit() {
    let src = graph();
    // `list` and `args` fit on their own; the arena holding both (256-byte aligned) does not.
    let limits = Limits {
        max_buffer_size: 1030,
        ..Limits::default()
    };
    let plan = load_str(Path::new("t.ron"), &src)
        .and_then(|d| compile_with(&d, &ParamSet::default(), &Limits::default()))
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(plan.arena.size > 1030, "arena {}", plan.arena.size);
    assert_one(
        &src,
        &ParamSet::default(),
        &limits,
        expr(&src, "\"n * 4\""),
        &format!(
            "the buffer arena is {} bytes, over the device's max_buffer_size 1030; its largest \
             resident is `list` (1024 bytes)",
            plan.arena.size
        ),
    );
}

#[test]
fn allocation_over_the_budget() {
    let src = graph();
    let desc = load_str(Path::new("t.ron"), &src).unwrap_or_else(|e| panic!("{e}"));
    let plan = compile_with(&desc, &ParamSet::default(), &Limits::default())
        .unwrap_or_else(|e| panic!("{e}"));
    let allocated = plan.memory.allocated_bytes;
    let within = Limits::default().with_budget(allocated);
    compile_with(&desc, &ParamSet::default(), &within).unwrap_or_else(|e| panic!("{e}"));
    assert_one(
        &src,
        &ParamSet::default(),
        &Limits::default().with_budget(allocated - 1),
        expr(&src, "\"w\", height: \"h\""),
        &format!(
            "the plan allocates {allocated} bytes, over the budget of {}; its largest resource \
             is `img` (8192 bytes)",
            allocated - 1
        ),
    );
}

#[test]
fn depth_clear_outside_zero_to_one() {
    assert_one(
        DEPTH,
        &ParamSet::default(),
        &Limits::default(),
        pos(DEPTH, "Depth(\"z\""),
        "pass `clear` clears depth `z` to -1: expected a value in [0, 1]",
    );
    compiles(
        &DEPTH.replace("Clear(-1)", "Clear(1)"),
        &ParamSet::default(),
        &Limits::default(),
    )
    .unwrap_or_else(|e| panic!("{e}"));
}
