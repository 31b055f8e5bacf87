//! `--limits` (another device's limits: a named set or a RON file) and `--budget` on `plan` and
//! `render`: a plan over them is refused at the expression that produced the figure, a bad
//! option or limits file at its own position, and a render over them writes nothing.
//!
//! What each test checks:
//! - `a_screen_over_webgl2s_texture_limit`: `--limits webgl2` (2048) refuses a 4096-wide
//!   screen at `screen.w` in frame.ron's `back_buffer`; `--limits default` accepts it
//! - `a_limits_file_lowers_one_field_of_its_base`: a file with `base: "downlevel"` and
//!   `max_texture_dimension_2d: 512` refuses a 640-wide screen with the file's 512
//! - `a_limits_file_with_an_unknown_base_or_field`: both errors at the file's line and column
//! - `an_unknown_limit_set_or_a_bad_budget`: `--limits:1:1` and `--budget:1:1` messages
//! - `the_budget_is_exact_to_the_byte`: a budget of the plan's own allocated bytes compiles,
//!   one byte less is refused naming both figures
//! - `render_over_a_budget_writes_nothing`: exit 1 and no PNG

mod cli_support;

use cli_support::{epigraph, position, scratch, text};
use std::path::Path;

const GRAPH: &str = "graphs/frame.ron";

/// Exit 1 without a panic; the first line of stderr.
fn refused(args: &[&str]) -> String {
    let out = epigraph(args);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    stderr.lines().next().unwrap_or("").to_owned()
}

fn accepted(args: &[&str]) -> String {
    let out = epigraph(args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{args:?}: {}",
        text(&out.stderr)
    );
    text(&out.stdout)
}

/// Where frame.ron's back buffer takes its width from `screen.w`.
fn back_buffer_width() -> String {
    position(GRAPH, "name: \"back_buffer\"", "screen.w\"")
}

#[test]
fn a_screen_over_webgl2s_texture_limit() {
    let e = refused(&["plan", GRAPH, "--size", "4096x2304", "--limits", "webgl2"]);
    assert_eq!(
        e,
        format!(
            "{}: width of `back_buffer` `screen.w` gives 4096: over the device's \
             max_texture_dimension_2d 2048",
            back_buffer_width()
        )
    );
    accepted(&["plan", GRAPH, "--size", "4096x2304", "--limits", "default"]);
}

fn limits_file(test: &str, body: &str) -> String {
    let path = scratch(test).join("device.ron");
    std::fs::write(&path, body).unwrap();
    path.to_str().unwrap().to_owned()
}

#[test]
fn a_limits_file_lowers_one_field_of_its_base() {
    let file = limits_file(
        "limits_file_lowers",
        "// a small device\n(\n    base: \"downlevel\",\n    max_texture_dimension_2d: 512,\n)\n",
    );
    let e = refused(&["plan", GRAPH, "--size", "640x360", "--limits", &file]);
    assert_eq!(
        e,
        format!(
            "{}: width of `back_buffer` `screen.w` gives 640: over the device's \
             max_texture_dimension_2d 512",
            back_buffer_width()
        )
    );
    accepted(&[
        "plan",
        GRAPH,
        "--size",
        "512x288",
        "--profile",
        "lavapipe",
        "--limits",
        &file,
    ]);
}

#[test]
fn a_limits_file_with_an_unknown_base_or_field() {
    let base = limits_file("limits_file_base", "(\n    base: \"tiny\",\n)\n");
    let e = refused(&["plan", GRAPH, "--limits", &base]);
    assert_eq!(
        e,
        format!(
            "{base}:2:11: unknown limit set `tiny` (expected one of: default, downlevel, webgl2)"
        )
    );
    let field = limits_file("limits_file_field", "(\n    max_texture_size: 4,\n)\n");
    let e = refused(&["plan", GRAPH, "--limits", &field]);
    assert!(e.starts_with(&format!("{field}:2:")), "{e}");
    assert!(e.contains("max_texture_size"), "{e}");
}

#[test]
fn an_unknown_limit_set_or_a_bad_budget() {
    let e = refused(&["plan", GRAPH, "--limits", "huge"]);
    assert_eq!(
        e,
        "--limits:1:1: `huge`: expected one of default, downlevel, webgl2 or a .ron limits file"
    );
    let e = refused(&["plan", GRAPH, "--budget", "lots"]);
    assert_eq!(
        e,
        "--budget:1:1: `lots`: expected bytes, e.g. 1048576, 64MiB or 1.5GiB"
    );
}

/// The plan's allocated bytes, from `plan --json`.
fn allocated_bytes(args: &[&str]) -> u64 {
    let mut all = vec!["plan", GRAPH, "--json"];
    all.extend_from_slice(args);
    let json: serde_json::Value = serde_json::from_str(&accepted(&all)).unwrap();
    json["memory"]["allocated_bytes"].as_u64().unwrap()
}

#[test]
fn the_budget_is_exact_to_the_byte() {
    let size = ["--size", "64x36", "--profile", "lavapipe"];
    let bytes = allocated_bytes(&size);
    let fits = bytes.to_string();
    let mut args = vec!["plan", GRAPH, "--budget", &fits];
    args.extend_from_slice(&size);
    accepted(&args);
    let short = (bytes - 1).to_string();
    let mut args = vec!["plan", GRAPH, "--budget", &short];
    args.extend_from_slice(&size);
    let e = refused(&args);
    let message =
        format!("the plan allocates {bytes} bytes, over the budget of {short}; its largest");
    assert!(e.contains(&message), "{e}");
    assert!(e.starts_with("graphs/"), "unpositioned: {e}");
}

#[test]
fn render_over_a_budget_writes_nothing() {
    let png = scratch("render_over_budget").join("r.png");
    let e = refused(&[
        "render",
        "--size",
        "32x18",
        "--profile",
        "lavapipe",
        "--budget",
        "64KiB",
        "--out",
        png.to_str().unwrap(),
    ]);
    assert!(e.contains("over the budget of 65536"), "{e}");
    assert!(!Path::new(&png).exists());
}
