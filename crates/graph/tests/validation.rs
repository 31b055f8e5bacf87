//! One test per validation rule: the message and its line and column.

use epigraph_graph::{compile, load_str, Errors, ParamSet};
use std::path::Path;

const BASE: &str = r#"(
    version: 1,
    params: { "w": 64, "h": 32 },
    uniforms: ["u"],
    textures: [
        (name: "a", format: "rgba16float", width: "w", height: "h"),
        (name: "out", format: "rgba16float", width: "w", height: "h"),
    ],
    buffers: [(name: "args", size: 16)],
    exports: ["out"],
    passes: [
        (name: "p1", kind: Compute(dispatch: Threads("w", "h", 1)), shader: "s.wgsl", entry: "main",
         uses: [Uniform("u"), StorageWrite("a")]),
        (name: "p2", kind: Compute(dispatch: Threads("w", "h", 1)), shader: "s.wgsl", entry: "main",
         uses: [Sampled("a"), StorageWrite("out")]),
    ],
)"#;

/// 1-based line and column of the first occurrence of `needle`, plus `shift` columns.
fn pos(src: &str, needle: &str, shift: u32) -> (u32, u32) {
    pos_nth(src, needle, 0, shift)
}

/// 1-based line and column of the `nth` (0-based) occurrence of `needle`, plus `shift`.
fn pos_nth(src: &str, needle: &str, nth: usize, shift: u32) -> (u32, u32) {
    let byte = src
        .match_indices(needle)
        .nth(nth)
        .unwrap_or_else(|| panic!("`{needle}` not in source"))
        .0;
    let before = &src[..byte];
    let line = before.matches('\n').count() as u32 + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) as u32 + 1;
    (line, column + shift)
}

fn errors_with(src: &str, params: &ParamSet) -> Vec<(u32, u32, String)> {
    let result = load_str(Path::new("t.ron"), src).and_then(|d| compile(&d, params));
    let errors: Errors = match result {
        Ok(_) => panic!("expected errors, the graph compiled"),
        Err(e) => e,
    };
    for e in errors.list() {
        assert_eq!(e.location.file, Path::new("t.ron"), "{e}");
    }
    errors
        .list()
        .iter()
        .map(|e| (e.location.line, e.location.column, e.message.clone()))
        .collect()
}

fn errors(src: &str) -> Vec<(u32, u32, String)> {
    errors_with(src, &ParamSet::default())
}

fn edit(from: &str, to: &str) -> String {
    assert!(BASE.contains(from), "`{from}` not in BASE");
    BASE.replacen(from, to, 1)
}

/// Exactly one error, at `at`, whose message is `message`.
fn assert_one(found: &[(u32, u32, String)], at: (u32, u32), message: &str) {
    assert_eq!(found.len(), 1, "{found:#?}");
    assert_eq!((found[0].0, found[0].1), at, "{found:#?}");
    assert_eq!(found[0].2, message);
}

#[test]
fn base_graph_compiles() {
    let desc = load_str(Path::new("t.ron"), BASE).expect("loads");
    let plan = compile(&desc, &ParamSet::default()).expect("compiles");
    assert_eq!(plan.passes.len(), 2);
}

#[test]
fn ron_syntax_error_has_its_position() {
    let src = edit("exports: [\"out\"],", "exports: [\"out\" \"x\"],");
    let found = errors(&src);
    assert_eq!(found.len(), 1, "{found:#?}");
    assert_eq!((found[0].0, found[0].1), pos(&src, "\"x\"", 0));
    assert!(found[0].2.starts_with("RON: "), "{}", found[0].2);
}

#[test]
fn unknown_field_is_a_ron_error_at_the_field() {
    let src = edit("exports: [\"out\"],", "exprots: [\"out\"],");
    let found = errors(&src);
    assert_eq!((found[0].0, found[0].1), pos(&src, "exprots", 0));
    assert!(found[0].2.contains("exprots"), "{}", found[0].2);
}

#[test]
fn unsupported_version() {
    let src = edit("version: 1", "version: 2");
    assert_one(
        &errors(&src),
        pos(&src, "2,", 0),
        "unsupported schema version 2 (expected 1)",
    );
}

#[test]
fn unknown_format() {
    let src = edit("format: \"rgba16float\"", "format: \"rgba16flaot\"");
    assert_one(
        &errors(&src),
        pos(&src, "\"rgba16flaot\"", 0),
        "unknown texture format `rgba16flaot` of `a` (expected a wgpu-types name such as \
         `rgba16float`, `r32uint` or `depth32float`)",
    );
}

#[test]
fn duplicate_resource_name() {
    let src = edit("(name: \"out\",", "(name: \"a\",");
    let found = errors(&src);
    let at = pos_nth(&src, "(name: \"a\"", 1, 0);
    assert!(
        found.iter().any(|e| (e.0, e.1) == at
            && e.2 == "duplicate resource name `a` (first declared at t.ron:6:9)"),
        "{found:#?}"
    );
}

#[test]
fn duplicate_pass_name() {
    let src = edit("(name: \"p2\"", "(name: \"p1\"");
    let found = errors(&src);
    assert_one(
        &found,
        pos_nth(&src, "(name: \"p1\"", 1, 0),
        "duplicate pass name `p1` (first declared at t.ron:12:9)",
    );
}

#[test]
fn empty_stage_name() {
    let src = edit("(name: \"p2\",", "(name: \"p2\", stage: \" \",");
    assert_one(
        &errors(&src),
        pos(&src, "\" \"", 0),
        "pass `p2` has an empty `stage` (name one, or leave the field out)",
    );
}

#[test]
fn unknown_resource_in_a_use_points_at_the_name() {
    let src = edit("Sampled(\"a\")", "Sampled(\"b\")");
    assert_one(
        &errors(&src),
        pos(&src, "\"b\"", 0),
        "pass `p2` uses unknown resource `b` (declare it in `textures` or `buffers`)",
    );
}

#[test]
fn unknown_parameter_points_inside_the_expression() {
    let src = edit(
        "width: \"w\", height: \"h\"),\n        (name: \"out\"",
        "width: \"2 * ww\", height: \"h\"),\n        (name: \"out\"",
    );
    assert_one(&errors(&src), pos(&src, "ww", 0), "unknown parameter `ww`");
}

#[test]
fn parameter_cycle_is_printed() {
    let src = edit("\"w\": 64, \"h\": 32", "\"w\": \"h * 2\", \"h\": \"w / 2\"");
    let found = errors(&src);
    // `h` is resolved first; the cycle closes at the `h` inside w's default.
    assert_one(
        &found,
        pos(&src, "h * 2", 0),
        "parameter cycle: h -> w -> h",
    );
}

#[test]
fn expression_syntax_error_has_its_offset() {
    let src = edit("Threads(\"w\", \"h\", 1)), shader: \"s.wgsl\", entry: \"main\",\n         uses: [Sampled", "Threads(\"w\", \"h +* 2\", 1)), shader: \"s.wgsl\", entry: \"main\",\n         uses: [Sampled");
    assert_one(
        &errors(&src),
        pos(&src, "* 2", 0),
        "expected a number, a parameter name or `(`, found `*`",
    );
}

#[test]
fn non_positive_and_fractional_sizes() {
    let src = edit(
        "width: \"w\", height: \"h\"),\n        (name: \"out\"",
        "width: \"w - 64\", height: \"h / 64\"),\n        (name: \"out\"",
    );
    let found = errors(&src);
    assert_eq!(found.len(), 2, "{found:#?}");
    assert_eq!((found[0].0, found[0].1), pos(&src, "w - 64", 0));
    assert_eq!(
        found[0].2,
        "width of `a` `w - 64` gives 0: expected at least 1"
    );
    assert_eq!((found[1].0, found[1].1), pos(&src, "h / 64", 0));
    assert_eq!(
        found[1].2,
        "height of `a` `h / 64` gives 0.5: expected a whole number (use floor, ceil or round)"
    );
}

#[test]
fn read_of_a_resource_nothing_writes() {
    let src = edit(
        "uses: [Uniform(\"u\"), StorageWrite(\"a\")]",
        "uses: [Uniform(\"u\")]",
    );
    assert_one(
        &errors(&src),
        pos(&src, "\"a\"), StorageWrite(\"out\")", 0),
        "pass `p2` reads `a`, but no pass writes it before or after and it is not imported (or history)",
    );
}

#[test]
fn two_writers_without_order() {
    let src = edit(
        "uses: [Sampled(\"a\"), StorageWrite(\"out\")]",
        "uses: [StorageWrite(\"a\"), StorageWrite(\"out\")]",
    );
    assert_one(
        &errors(&src),
        pos_nth(&src, "StorageWrite(\"a\")", 1, 13),
        "`a` is written by `p1` and by `p2` with no order between them (`p2` neither reads `a` nor depends on `p1`)",
    );
}

#[test]
fn cycle_between_passes_is_printed() {
    // p1 reads `out` before anything writes it, so it reads p2's result; p2 reads p1's `a`.
    let src = edit(
        "uses: [Uniform(\"u\"), StorageWrite(\"a\")]",
        "uses: [Uniform(\"u\"), Sampled(\"out\"), StorageWrite(\"a\")]",
    );
    assert_one(
        &errors(&src),
        pos(&src, "(name: \"p1\"", 0),
        "cycle between passes: `p1` -(a)-> `p2` -(out)-> `p1`",
    );
}

#[test]
fn storage_write_to_a_depth_format() {
    let src = edit(
        "(name: \"a\", format: \"rgba16float\"",
        "(name: \"a\", format: \"depth32float\"",
    );
    let found = errors(&src);
    assert!(found.iter().any(|e| (e.0, e.1) == pos(&src, "\"a\")]", 0)
        && e.2 == "pass `p1`: StorageWrite access to `a` (depth32float): a depth format cannot be a storage texture"), "{found:#?}");
}

#[test]
fn storage_write_to_a_format_without_storage_binding() {
    let src = edit(
        "(name: \"a\", format: \"rgba16float\"",
        "(name: \"a\", format: \"rgba8unorm-srgb\"",
    );
    assert_one(
        &errors(&src),
        pos(&src, "\"a\")]", 0),
        "pass `p1`: StorageWrite access to `a` (rgba8unorm-srgb): the format has no write-only storage binding under the declared features",
    );
}

#[test]
fn read_write_storage_needs_a_32_bit_single_channel_format() {
    let src = edit("StorageWrite(\"a\")", "StorageReadWrite(\"a\")");
    assert_one(
        &errors(&src),
        pos(&src, "\"a\")]", 0),
        "pass `p1`: StorageReadWrite access to `a` (rgba16float): the format has no read-write (only r32float, r32uint and r32sint have one) storage binding under the declared features",
    );
}

#[test]
fn filtering_an_integer_texture() {
    let src = edit(
        "(name: \"a\", format: \"rgba16float\"",
        "(name: \"a\", format: \"r32uint\"",
    )
    .replacen("Sampled(\"a\")", "Filtered(\"a\")", 1);
    assert_one(
        &errors(&src),
        pos(&src, "\"a\"), StorageWrite(\"out\")", 0),
        "pass `p2`: Filtered access to `a` (r32uint): integer formats cannot be filtered; use Sampled",
    );
}

#[test]
fn filtering_float32_needs_the_feature() {
    let src = edit(
        "(name: \"a\", format: \"rgba16float\"",
        "(name: \"a\", format: \"r32float\"",
    )
    .replacen("Sampled(\"a\")", "Filtered(\"a\")", 1);
    let message = "pass `p2`: Filtered access to `a` (r32float): 32-bit float formats are filterable only with the feature `float32_filterable`";
    assert_one(
        &errors(&src),
        pos(&src, "\"a\"), StorageWrite(\"out\")", 0),
        message,
    );
    let with_feature = src.replacen(
        "uniforms:",
        "features: [\"float32_filterable\"],\n    uniforms:",
        1,
    );
    let desc = load_str(Path::new("t.ron"), &with_feature).expect("loads");
    assert!(compile(&desc, &ParamSet::default()).is_ok());
}

#[test]
fn depth_attachment_with_a_colour_format() {
    let src = edit(
        "(name: \"p2\", kind: Compute(dispatch: Threads(\"w\", \"h\", 1))",
        "(name: \"p2\", kind: Fullscreen",
    )
    .replacen(
        "StorageWrite(\"out\")",
        "Depth(\"out\", Clear(1.0), ReadWrite)",
        1,
    );
    assert_one(
        &errors(&src),
        pos(&src, "\"out\", Clear", 0),
        "pass `p2`: Depth access to `out` (rgba16float): a depth attachment needs a depth format (depth16unorm, depth24plus, depth24plus-stencil8, depth32float or depth32float-stencil8)",
    );
}

#[test]
fn colour_attachment_with_a_depth_format() {
    let src = edit(
        "(name: \"p2\", kind: Compute(dispatch: Threads(\"w\", \"h\", 1))",
        "(name: \"p2\", kind: Fullscreen",
    )
    .replacen(
        "StorageWrite(\"out\")",
        "Color(\"out\", Clear(0, 0, 0, 0))",
        1,
    )
    .replacen(
        "(name: \"out\", format: \"rgba16float\"",
        "(name: \"out\", format: \"depth24plus\"",
        1,
    );
    assert_one(
        &errors(&src),
        pos(&src, "\"out\", Clear", 0),
        "pass `p2`: Color access to `out` (depth24plus): a colour attachment needs a colour format; use Depth",
    );
}

#[test]
fn compute_pass_with_an_attachment() {
    let src = edit("StorageWrite(\"out\")", "Color(\"out\", Load)");
    let found = errors(&src);
    assert!(
        found
            .iter()
            .any(|e| (e.0, e.1) == pos(&src, "(name: \"p2\"", 0)
                && e.2 == "pass `p2` is a compute pass: it cannot have Color or Depth attachments"),
        "{found:#?}"
    );
}

#[test]
fn export_nothing_writes() {
    let src = edit(
        "uses: [Sampled(\"a\"), StorageWrite(\"out\")]",
        "uses: [Sampled(\"a\")]",
    );
    assert_one(
        &errors(&src),
        pos(&src, "\"out\"]", 0),
        "export `out` is written by no enabled pass (expected a pass with a writing access to it)",
    );
}

#[test]
fn export_written_only_by_a_disabled_pass() {
    let src = edit(
        "uses: [Sampled(\"a\"), StorageWrite(\"out\")]",
        "uses: [Sampled(\"a\"), StorageWrite(\"out\")], enabled_if: \"w > 100\"",
    );
    assert_one(
        &errors(&src),
        pos(&src, "\"out\"]", 0),
        "export `out` is written by no enabled pass (expected a pass with a writing access to it)",
    );
}

#[test]
fn unknown_export_name() {
    let src = edit("exports: [\"out\"]", "exports: [\"out\", \"nope\"]");
    assert_one(
        &errors(&src),
        pos(&src, "\"nope\"", 0),
        "unknown resource `nope` in exports (declare it in `textures` or `buffers`)",
    );
}

#[test]
fn unknown_feature() {
    let src = edit(
        "uniforms:",
        "features: [\"float32_filterble\"],\n    uniforms:",
    );
    assert_one(
        &errors(&src),
        pos(&src, "\"float32_filterble\"", 0),
        "unknown feature `float32_filterble` (expected a wgpu feature name in snake case, e.g. `float32_filterable`)",
    );
}

#[test]
fn unknown_uniform_block() {
    let src = edit("Uniform(\"u\")", "Uniform(\"v\")");
    assert_one(
        &errors(&src),
        pos(&src, "\"v\"", 0),
        "pass `p1` binds unknown uniform block `v` (declare it in `uniforms`)",
    );
}

#[test]
fn buffer_used_as_a_texture() {
    let src = edit("Sampled(\"a\")", "Sampled(\"a\"), Sampled(\"args\")");
    assert_one(
        &errors(&src),
        pos(&src, "\"args\")", 0),
        "pass `p2`: `args` is a buffer; Sampled needs a texture",
    );
}

#[test]
fn indirect_offset_beyond_the_buffer() {
    let src = edit(
        "Threads(\"w\", \"h\", 1)), shader: \"s.wgsl\", entry: \"main\",\n         uses: [Sampled",
        "Indirect(\"args\", 8)), shader: \"s.wgsl\", entry: \"main\",\n         uses: [Sampled",
    )
    .replacen(
        "uses: [Uniform(\"u\"), StorageWrite(\"a\")]",
        "uses: [Uniform(\"u\"), StorageWrite(\"a\"), StorageWrite(\"args\")]",
        1,
    );
    assert_one(
        &errors(&src),
        pos(&src, "8))", 0),
        "indirect offset 8 into `args` (16 bytes): expected a multiple of 4 with 12 bytes of arguments after it",
    );
}

#[test]
fn duplicate_use_in_one_pass() {
    let src = edit(
        "uses: [Sampled(\"a\"), StorageWrite(\"out\")]",
        "uses: [Sampled(\"a\"), Filtered(\"a\"), StorageWrite(\"out\")]",
    );
    assert_one(
        &errors(&src),
        pos(&src, "\"a\"), StorageWrite(\"out\")", 0),
        "pass `p2` uses `a` twice (first at 15:25); one access per resource and pass, unless each names a view and the views share no mip of a layer",
    );
}

#[test]
fn unknown_override_names_its_origin() {
    let mut set = ParamSet::default();
    set.parse_set("slices=16").expect("parses");
    let desc = load_str(Path::new("t.ron"), BASE).expect("loads");
    let e = compile(&desc, &set).expect_err("unknown");
    assert_eq!(
        e.to_string(),
        "--set:1:1: unknown parameter `slices` (the graph declares: h, w)"
    );
    let e = set.parse_set("w=2 +").expect_err("syntax");
    assert_eq!(
        e.to_string(),
        "--set:1:6: expected a number, a parameter name or `(`, found the end"
    );
}

#[test]
fn every_error_is_reported_at_once() {
    let src = edit("Sampled(\"a\")", "Sampled(\"b\")")
        .replacen("Uniform(\"u\")", "Uniform(\"v\")", 1)
        .replacen("format: \"rgba16float\"", "format: \"rgba16flaot\"", 1);
    assert_eq!(errors(&src).len(), 3);
}

#[test]
fn expression_that_is_not_finite() {
    let src = edit(
        "height: \"h\"),\n        (name: \"out\"",
        "height: \"log2(w - 64)\"),\n        (name: \"out\"",
    );
    assert_one(
        &errors(&src),
        pos(&src, "log2(w - 64)", 0),
        "height of `a` `log2(w - 64)` gives -inf: expected a finite number",
    );
}

#[test]
fn unknown_parameter_in_a_condition() {
    let src = edit(
        "uses: [Sampled(\"a\"), StorageWrite(\"out\")]",
        "uses: [Sampled(\"a\"), StorageWrite(\"out\")], enabled_if: \"use_tres\"",
    );
    let found = errors(&src);
    assert!(
        found.iter().any(
            |e| (e.0, e.1) == pos(&src, "use_tres", 0) && e.2 == "unknown parameter `use_tres`"
        ),
        "{found:#?}"
    );
}

#[test]
fn too_many_mips() {
    let src = edit(
        "width: \"w\", height: \"h\"),\n        (name: \"out\"",
        "width: \"w\", height: \"h\", mips: 8),\n        (name: \"out\"",
    );
    assert_one(
        &errors(&src),
        pos(&src, "8),", 0),
        "`a` has 8 mips but a 64-texel extent allows at most 7",
    );
}

#[test]
fn two_dimensional_texture_with_depth() {
    let src = edit(
        "width: \"w\", height: \"h\"),\n        (name: \"out\"",
        "width: \"w\", height: \"h\", depth: 4),\n        (name: \"out\"",
    );
    assert_one(
        &errors(&src),
        pos(&src, "4),", 0),
        "`a` is 2D: depth must be 1 (use `layers` or `dimension: D3`)",
    );
}

#[test]
fn listed_twice_in_exports() {
    let src = edit("exports: [\"out\"]", "exports: [\"out\", \"out\"]");
    assert_one(
        &errors(&src),
        pos(&src, "\"out\"]", 0),
        "`out` is listed twice in exports",
    );
}

#[test]
fn attachments_of_one_pass_must_have_one_size() {
    let src = edit(
        "(name: \"p2\", kind: Compute(dispatch: Threads(\"w\", \"h\", 1))",
        "(name: \"p2\", kind: Fullscreen",
    )
    .replacen(
        "StorageWrite(\"out\")",
        "Color(\"out\", Load), Color(\"a\", Load)",
        1,
    )
    .replacen("Sampled(\"a\"), ", "", 1)
    .replacen(
        "(name: \"a\", format: \"rgba16float\", width: \"w\"",
        "(name: \"a\", format: \"rgba16float\", width: \"w / 2\"",
        1,
    )
    .replacen(
        "StorageWrite(\"a\")",
        "StorageWrite(\"a\"), StorageWrite(\"out\")",
        1,
    );
    let found = errors(&src);
    assert!(
        found.iter().any(|e| (e.0, e.1) == pos(&src, "\"a\", Load", 0)
            && e.2 == "pass `p2`: attachment `a` is 32x32 but `out` is 64x32; attachments of a pass must have one size"),
        "{found:#?}"
    );
}

#[test]
fn copy_between_different_formats() {
    let src = edit(
        "(name: \"p2\", kind: Compute(dispatch: Threads(\"w\", \"h\", 1)), shader: \"s.wgsl\", entry: \"main\",\n         uses: [Sampled(\"a\"), StorageWrite(\"out\")]),",
        "(name: \"p2\", kind: Copy(from: \"a\", to: \"out\")),",
    )
    .replacen("(name: \"out\", format: \"rgba16float\"", "(name: \"out\", format: \"rgba32float\"", 1);
    assert_one(
        &errors(&src),
        pos(&src, "\"out\"))", 0),
        "copy from `a` (rgba16float [64, 32, 1]) to `out` (rgba32float [64, 32, 1]): expected the same format and extent",
    );
}

#[test]
fn shader_kinds_and_entries() {
    let src = edit(
        "shader: \"s.wgsl\", entry: \"main\",\n         uses: [Uniform",
        "shader: \"s.glsl\",\n         uses: [Uniform",
    );
    let found = errors(&src);
    assert_eq!(found.len(), 2, "{found:#?}");
    assert_eq!(
        (found[0].0, found[0].1, found[0].2.as_str()),
        (12, 9, "pass `p1` needs an `entry` point")
    );
    assert_eq!((found[1].0, found[1].1), pos(&src, "\"s.glsl\"", 0));
    assert_eq!(
        found[1].2,
        "shader `s.glsl` of pass `p1`: expected a .wgsl file"
    );
    let render = edit(
        "(name: \"p2\", kind: Compute(dispatch: Threads(\"w\", \"h\", 1))",
        "(name: \"p2\", kind: Render(vertices: 3)",
    )
    .replacen("StorageWrite(\"out\")", "Color(\"out\", Load)", 1);
    assert_one(
        &errors(&render),
        pos(&render, "(name: \"p2\"", 0),
        "pass `p2` draws with a vertex shader: it needs a `vertex_entry`",
    );
}

#[test]
fn imported_history_resource() {
    let src = edit(
        "(name: \"a\", format: \"rgba16float\", width: \"w\", height: \"h\")",
        "(name: \"a\", format: \"rgba16float\", width: \"w\", height: \"h\", history: true)",
    )
    .replacen("exports:", "imports: [\"a\"],\n    exports:", 1);
    let found = errors(&src);
    assert!(
        found.iter().any(|e| (e.0, e.1) == (6, 9)
            && e.2 == "`a` is imported and so cannot be a history resource"),
        "{found:#?}"
    );
}

#[test]
fn missing_subgraph_file() {
    let src = edit(
        "passes: [",
        "subgraphs: [(name: \"s\", file: \"missing_child.ron\")],\n    passes: [",
    );
    let found = errors(&src);
    assert_eq!(found.len(), 1, "{found:#?}");
    assert_eq!((found[0].0, found[0].1), pos(&src, "(name: \"s\"", 0));
    assert!(
        found[0]
            .2
            .starts_with("subgraph `s`: cannot read the file: "),
        "{}",
        found[0].2
    );
}

#[test]
fn duplicate_parameter() {
    let src = edit("\"w\": 64, \"h\": 32", "\"w\": 64, \"h\": 32, \"w\": 128");
    assert_one(
        &errors(&src),
        pos(&src, "128", 0),
        "duplicate parameter `w` (first written at 3:20)",
    );
}

/// BASE with p2 a fullscreen draw into `out` with `viewport` (and more fields after it).
fn draw_with(viewport: &str) -> String {
    edit(
        "(name: \"p2\", kind: Compute(dispatch: Threads(\"w\", \"h\", 1)), shader: \"s.wgsl\", entry: \"main\",\n         uses: [Sampled(\"a\"), StorageWrite(\"out\")]),",
        &format!(
            "(name: \"p2\", kind: Fullscreen, shader: \"s.wgsl\", entry: \"main\",\n         {viewport}uses: [Sampled(\"a\"), Color(\"out\", Load)]),"
        ),
    )
    .replacen("StorageWrite(\"a\")", "StorageWrite(\"a\"), StorageWrite(\"out\")", 1)
}

/// BASE with p2 a copy from `a` to `out`, with `region` (empty for a whole copy).
fn copy_with(region: &str) -> String {
    edit(
        "(name: \"p2\", kind: Compute(dispatch: Threads(\"w\", \"h\", 1)), shader: \"s.wgsl\", entry: \"main\",\n         uses: [Sampled(\"a\"), StorageWrite(\"out\")]),",
        &format!("(name: \"p2\", kind: Copy(from: \"a\", to: \"out\"{region})),"),
    )
    .replacen("StorageWrite(\"a\")", "StorageWrite(\"a\"), StorageWrite(\"out\")", 1)
}

#[test]
fn viewports_regions_and_constants_reach_the_plan() {
    let compiled = |src: &str| {
        let desc = load_str(Path::new("t.ron"), src).expect("loads");
        compile(&desc, &ParamSet::default()).expect("compiles")
    };
    let rect = |x, y, width, height| epigraph_graph::plan::Rect {
        x,
        y,
        width,
        height,
    };
    let plan = compiled(&draw_with(
        "viewport: (x: \"w - w / 4\", y: 0, width: \"w / 4\", height: \"h\"),\n         constants: { \"LEVEL\": \"w / 32\", \"B\": 0.5 },\n         ",
    ));
    let draw = plan.passes.iter().find(|p| p.name == "p2").expect("p2");
    assert_eq!(draw.viewport, Some(rect(48, 0, 16, 32)));
    let constants: Vec<(&str, f64)> = draw
        .constants
        .iter()
        .map(|c| (c.name.as_str(), c.value))
        .collect();
    assert_eq!(constants, [("B", 0.5), ("LEVEL", 2.0)], "sorted by name");
    let plan = compiled(&copy_with(
        ", region: (x: 8, y: 4, width: \"w - 8\", height: 28)",
    ));
    let copy = plan.passes.iter().find(|p| p.name == "p2").expect("p2");
    assert!(
        matches!(copy.kind, epigraph_graph::plan::PassKind::Copy { region: Some(r), .. } if r == rect(8, 4, 56, 28)),
        "{:?}",
        copy.kind
    );
}

#[test]
fn a_viewport_must_fit_its_attachment() {
    let src = draw_with(
        "viewport: (x: \"w / 2\", y: 0, width: \"w / 2 + 1\", height: \"h\"),\n         ",
    );
    assert_one(
        &errors(&src),
        pos(&src, "(x: \"w / 2\"", 0),
        "viewport of pass `p2` on attachment `out`: x 32..65, y 0..32 reaches past its 64x32 texels",
    );
    let src = draw_with("viewport: (x: 0, y: 0, width: \"w\", height: 0),\n         ");
    assert_one(
        &errors(&src),
        pos(&src, "0),\n", 0),
        "viewport of pass `p2` height `0` gives 0: expected at least 1",
    );
}

#[test]
fn only_draws_take_a_viewport() {
    let src = BASE.replacen(
        "uses: [Uniform(\"u\"), StorageWrite(\"a\")]",
        "viewport: (x: 0, y: 0, width: 1, height: 1),\n         uses: [Uniform(\"u\"), StorageWrite(\"a\")]",
        1,
    );
    assert_one(
        &errors(&src),
        pos(&src, "(x: 0", 0),
        "pass `p1` does not draw: a viewport applies to Fullscreen, Render and Draw passes",
    );
}

#[test]
fn a_copy_region_must_fit_both_textures() {
    let src = copy_with(", region: (x: 0, y: 16, width: 8, height: 17)").replacen(
        "(name: \"out\", format: \"rgba16float\", width: \"w\", height: \"h\"",
        "(name: \"out\", format: \"rgba16float\", width: \"w\", height: \"h + 8\"",
        1,
    );
    assert_one(
        &errors(&src),
        pos(&src, "(x: 0, y: 16", 0),
        "copy region on `a`: x 0..8, y 16..33 reaches past its 64x32 texels",
    );
    // A region copies between textures of different sizes, not of different formats.
    let src = copy_with(", region: (x: 0, y: 0, width: 8, height: 8)").replacen(
        "(name: \"out\", format: \"rgba16float\"",
        "(name: \"out\", format: \"rgba32float\"",
        1,
    );
    assert_one(
        &errors(&src),
        pos(&src, "(x: 0, y: 0", 0),
        "copy from `a` (rgba16float) to `out` (rgba32float): expected the same format",
    );
}

#[test]
fn constants_are_identifiers_with_finite_values() {
    let src = draw_with("constants: { \"2nd\": 1, \"ok\": \"1 / 0\" },\n         ");
    let found = errors(&src);
    assert_eq!(found.len(), 2, "{found:#?}");
    // A constant is located at its value.
    let at = pos(&src, "1, \"ok\"", 0);
    assert_eq!(
        (found[0].0, found[0].1, found[0].2.as_str()),
        (
            at.0,
            at.1,
            "constant `2nd` of pass `p2`: expected a WGSL identifier"
        )
    );
    assert_eq!(
        (found[1].0, found[1].1),
        pos(&src, "\"1 / 0\"", 1),
        "{found:#?}"
    );
    assert_eq!(
        found[1].2,
        "constant `ok` of pass `p2` gives inf: expected a finite number"
    );
}

#[test]
fn defines_reach_the_shader_reference_sorted_and_evaluated() {
    let src = draw_with("defines: { \"ZED\": \"w / 32\", \"ALPHA\": 0 },\n         ");
    let desc = load_str(Path::new("t.ron"), &src).expect("loads");
    let plan = compile(&desc, &ParamSet::default()).expect("compiles");
    let draw = plan.passes.iter().find(|p| p.name == "p2").expect("p2");
    let shader = draw.shader.as_ref().expect("a shader");
    assert_eq!(
        shader.defines,
        [("ALPHA".to_owned(), 0.0), ("ZED".to_owned(), 2.0)],
        "sorted by name"
    );
}

#[test]
fn defines_are_identifiers_with_finite_values() {
    let src = draw_with("defines: { \"a-b\": 1, \"OK\": \"0 / 0\" },\n         ");
    let mut found = errors(&src);
    found.sort();
    assert_eq!(found.len(), 2, "{found:#?}");
    // A define is located at its value, as a constant is.
    let at = pos(&src, "1, \"OK\"", 0);
    assert_eq!(
        (found[0].0, found[0].1, found[0].2.as_str()),
        (
            at.0,
            at.1,
            "define `a-b` of pass `p2`: expected a WGSL identifier"
        )
    );
    let at = pos(&src, "\"0 / 0\"", 1);
    assert_eq!(
        (found[1].0, found[1].1, found[1].2.as_str()),
        (
            at.0,
            at.1,
            "define `OK` of pass `p2` gives NaN: expected a finite number"
        )
    );
}

#[test]
fn a_copy_takes_no_defines() {
    let src = copy_with(", region: (x: 0, y: 0, width: 8, height: 8)").replacen(
        "kind: Copy(",
        "defines: { \"A\": 1 },\n         kind: Copy(",
        1,
    );
    assert_one(
        &errors(&src),
        // At the define's value, where a define is located.
        pos(&src, "\"A\": 1", 5),
        "pass `p2` has no shader for its defines to select from",
    );
}

/// BASE with a repeated pair updating `args` in turn before `p1`, which reads it (`repeat`
/// as given).
fn repeated_with(repeat: &str) -> String {
    edit(
        "(name: \"p1\", kind: Compute(dispatch: Threads(\"w\", \"h\", 1)), shader: \"s.wgsl\", entry: \"main\",\n         uses: [Uniform(\"u\"), StorageWrite(\"a\")]),",
        &format!(
            "(name: \"init\", kind: Compute(dispatch: Threads(1, 1, 1)), shader: \"s.wgsl\", entry: \"main\",\n         \
             uses: [StorageWrite(\"args\")]),\n        \
             (name: \"step_{{i}}\", repeat: {repeat}, kind: Compute(dispatch: Threads(\"w * i\", \"h\", 1)),\n         \
             shader: \"s.wgsl\", entry: \"main\", constants: {{ \"K\": \"i * 10\" }}, enabled_if: \"i != 2\",\n         \
             uses: [Uniform(\"u\"), StorageReadWrite(\"args\")]),\n        \
             (name: \"mix_{{i}}\", repeat: {repeat}, kind: Compute(dispatch: Threads(\"w\", \"h\", 1)),\n         \
             shader: \"s.wgsl\", entry: \"main\", uses: [StorageReadWrite(\"args\")]),\n        \
             (name: \"p1\", kind: Compute(dispatch: Threads(\"w\", \"h\", 1)), shader: \"s.wgsl\", entry: \"main\",\n         \
             uses: [Uniform(\"u\"), StorageRead(\"args\"), StorageWrite(\"a\")]),"
        ),
    )
}

#[test]
fn repeated_passes_unroll_value_by_value_with_the_index_bound() {
    let src = repeated_with("(index: \"i\", from: 1, to: 3)");
    let desc = load_str(Path::new("t.ron"), &src).expect("loads");
    let plan = compile(&desc, &ParamSet::default()).expect("compiles");
    let names: Vec<&str> = plan.passes.iter().map(|p| p.name.as_str()).collect();
    // The pair unrolls together; step_2 is culled by its condition.
    assert_eq!(
        names,
        ["init", "step_1", "mix_1", "mix_2", "step_3", "mix_3", "p1", "p2"]
    );
    let step_3 = plan
        .passes
        .iter()
        .find(|p| p.name == "step_3")
        .expect("step_3");
    assert_eq!(step_3.constants[0].value, 30.0);
    assert_eq!(step_3.dispatch_at[0].text, "w * (3)");
    let culled: Vec<&str> = plan.culled.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(culled, ["step_2"]);
}

#[test]
fn a_repeat_needs_an_identifier_and_a_bounded_range() {
    let src = repeated_with("(index: \"2i\", from: 1, to: 3)");
    let found = errors(&src);
    assert_eq!(found.len(), 1, "{found:#?}");
    assert_eq!(found[0].2, "repeat index `2i`: expected an identifier");
    assert_eq!((found[0].0, found[0].1), pos(&src, "(index: \"2i\"", 0));
    let src = repeated_with("(index: \"i\", from: 1, to: 5000)");
    assert_eq!(
        errors(&src)[0].2,
        "repeat `i` from 1 to 5000: expected 1 to 1024 values"
    );
    let src = repeated_with("(index: \"i\", from: 3, to: 2)");
    assert_eq!(
        errors(&src)[0].2,
        "repeat `i` from 3 to 2: expected 1 to 1024 values"
    );
}

#[test]
fn an_error_in_a_copy_points_at_the_template_with_the_value() {
    // w * 0 threads: the copy for i = 0 fails at the template's dispatch expression.
    let src = repeated_with("(index: \"i\", from: 0, to: 1)");
    let found = errors(&src);
    let at = pos(&src, "\"w * i\"", 1);
    assert!(
        found
            .iter()
            .any(|(l, c, m)| (*l, *c) == at && m.contains("`w * (0)`")),
        "{found:#?}"
    );
}
