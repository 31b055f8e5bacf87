//! The `plan` and `dot` commands: exit codes and key output lines.

use std::path::PathBuf;
use std::process::{Command, Output};

fn epigraph(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_epigraph"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn help_lists_the_subcommands_and_succeeds() {
    let out = epigraph(&["--help"]);
    assert_eq!(out.status.code(), Some(0));
    let stdout = text(&out.stdout);
    assert!(stdout.contains("plan"), "{stdout}");
    assert!(stdout.contains("dot"), "{stdout}");
}

#[test]
fn plan_prints_order_culled_timeline_and_memory() {
    let out = epigraph(&["plan", "graphs/epipolar.ron", "--profile", "lavapipe"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    // 13 stages, the copy of level 1 and one compute pass per level 2 ..= log2(8).
    assert!(stdout.contains("passes (16):"), "{stdout}");
    let params = stdout.lines().next().unwrap_or_default();
    assert!(params.starts_with("params: "), "{params}");
    assert!(
        params.contains(" screen.w=256 ") && params.contains(" max_step=8 "),
        "{params}"
    );
    assert!(
        stdout
            .lines()
            .any(|l| l.trim_start().starts_with("0 reconstruct_z")),
        "{stdout}"
    );
    // 13 variant passes (the sun's interpolation and unwarp among them), the 2 refine passes
    // of the inscattering criterion, the 2 unshadowed passes, the one-dispatch build, the fragment build's 36 repeated passes (levels 2 ..= 13,
    // their odd twins and copies) and the compute build's levels 4 ..= 13 (minmax_build 2,
    // max_step 8).
    assert!(stdout.contains("culled (64):"), "{stdout}");
    assert!(
        stdout
            .lines()
            .any(|l| l.contains("tree_levels/min_max_level_2_fragment")
                && l.contains("minmax_build == 1")),
        "{stdout}"
    );
    assert!(stdout.contains("timeline"), "{stdout}");
    // scattered: 256 x 144 x 8 bytes, exported, alive over the last two passes.
    assert!(
        stdout
            .lines()
            .any(|l| l.contains("scattered") && l.contains("294912")),
        "{stdout}"
    );
    assert!(stdout.contains("requested (no aliasing):"), "{stdout}");
    assert!(stdout.contains("peak live (lower bound):"), "{stdout}");
}

#[test]
fn plan_json_has_passes_culled_resources_and_memory() {
    let out = epigraph(&[
        "plan",
        "graphs/epipolar.ron",
        "--size",
        "256x144",
        "--set",
        "slices=128",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(v["passes"][0]["name"], "reconstruct_z");
    assert_eq!(v["passes"][0]["stage"], "coordinates");
    // max_step 32: the compute build's levels 2 ..= 5 run, 6 ..= 13 are culled (with the
    // variants, the inscattering criterion's 2 refine passes, the 2 unshadowed passes and the
    // other builds' repeated passes).
    assert_eq!(v["culled"].as_array().map(Vec::len), Some(62));
    let resources = v["resources"].as_array().expect("resources");
    let end_points = resources
        .iter()
        .find(|r| r["name"] == "slice_end_points")
        .expect("slice_end_points");
    assert_eq!(end_points["bytes"], 128 * 16);
    assert_eq!(end_points["first_use"], 1);
    assert!(end_points["slot"].is_u64());
    let memory = &v["memory"];
    for key in ["requested_bytes", "allocated_bytes", "peak_live_bytes"] {
        assert!(memory[key].as_u64().is_some_and(|b| b > 0), "{key}");
    }
    assert!(memory["allocated_bytes"].as_u64() <= memory["requested_bytes"].as_u64());
}

#[test]
fn bad_override_exits_non_zero_with_the_position() {
    let out = epigraph(&["plan", "graphs/epipolar.ron", "--set", "slices=12*"]);
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(
        text(&out.stderr).trim(),
        "--set:1:11: expected a number, a parameter name or `(`, found the end"
    );
    let out = epigraph(&["plan", "graphs/epipolar.ron", "--set", "slicez=64"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).starts_with("--set:1:1: unknown parameter `slicez`"));
    let out = epigraph(&["plan", "graphs/epipolar.ron", "--size", "256by144"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("expected WxH"));
}

#[test]
fn broken_graph_exits_non_zero_with_file_line_column() {
    let path: PathBuf =
        std::env::temp_dir().join(format!("epigraph-cli-{}.ron", std::process::id()));
    std::fs::write(&path, "(\n  version: 1,\n  passes: [(name: \"p\", kind: Fullscreen, uses: [Color(\"nope\", Load)])],\n)").expect("write");
    let out = epigraph(&["plan", path.to_str().expect("utf-8")]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    let expected = format!(
        "{}:3:55: pass `p` uses unknown resource `nope` (declare it in `textures` or `buffers`)",
        path.display()
    );
    assert!(stderr.lines().any(|l| l == expected), "{stderr}");
    let missing = epigraph(&["plan", "graphs/does_not_exist.ron"]);
    assert_eq!(missing.status.code(), Some(1));
    assert!(
        text(&missing.stderr).starts_with("graphs/does_not_exist.ron:1:1: cannot read the file")
    );
}

#[test]
fn dot_draws_passes_resources_and_greys_culled_passes() {
    let out = epigraph(&["dot", "graphs/frame.ron", "--profile", "lavapipe"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let dot = text(&out.stdout);
    assert!(dot.starts_with("digraph plan {"));
    assert!(dot.trim_end().ends_with('}'));
    assert!(dot.contains("\"p:scatter/unwarp\" [shape=box"), "{dot}");
    assert!(dot
        .lines()
        .any(|l| l.contains("\"p:tonemap_brute_force\"") && l.contains("fillcolor=grey85")));
    assert!(dot
        .lines()
        .any(|l| l.contains("\"r:scatter/camera_z\"") && l.contains("slot ")));
    assert!(dot.contains("\"p:scatter/unwarp\" -> \"r:scattered_epipolar\";"));
    // Unused without stained glass: no slot, no lifetime; one escaped line break per line.
    let light_color = dot
        .lines()
        .find(|l| l.contains("\"r:light_color\""))
        .expect("light_color node");
    assert!(
        light_color.contains("light_color\\nrgba8unorm 256x256\\n262144 B, unused, passes -"),
        "{light_color}"
    );
}
