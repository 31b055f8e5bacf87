//! The page in a real browser: `web/build.sh` builds it, `tests/browser/check_page.mjs`
//! drives it in headless Chromium on SwiftShader's WebGPU, and the frames it reads back are
//! compared with `epigraph render` of the same scene, camera, size and profile (on lavapipe).
//! Node, Chromium and wasm-bindgen missing is a failure that says what to install.

#[allow(dead_code)] // the window helpers are the viewer tests'
mod view_support;

use epigraph_frame::fly::{drag_light, initial_speed};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;
use view_support::{psnr, rgb, SIZE};

const REPO: &str = env!("CARGO_MANIFEST_DIR");

/// The page's options for the frame every check compares.
const QUERY: &str = "scene=spot_colonnade&profile=lavapipe&size=160x90";

/// The least PSNR between the page's frame and `render`'s PNG.
const SAME_IMAGE_DB: f64 = 35.0;

/// Fails with how to install `tool` unless `tool --version` runs.
fn require(tool: &str, install: &str) {
    let runs = Command::new(tool)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    assert!(runs, "the browser tests need {tool}: {install}");
}

fn chromium() -> String {
    std::env::var("EPIGRAPH_CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".to_owned())
}

/// Builds the page once per test binary (web/build.sh) and installs the driver's packages.
fn built_page() -> &'static Path {
    static BUILT: OnceLock<PathBuf> = OnceLock::new();
    BUILT.get_or_init(|| {
        require("node", "apt-get install nodejs npm");
        require(
            &chromium(),
            "apt-get install chromium (or set EPIGRAPH_CHROMIUM)",
        );
        require(
            "wasm-bindgen",
            "cargo install wasm-bindgen-cli --version <the wasm-bindgen version in Cargo.lock>",
        );
        let repo = Path::new(REPO);
        let build = Command::new("bash")
            .arg(repo.join("web/build.sh"))
            .output()
            .expect("runs bash");
        assert!(
            build.status.success(),
            "web/build.sh failed:\n{}",
            String::from_utf8_lossy(&build.stderr)
        );
        let browser = repo.join("tests/browser");
        if !browser.join("node_modules/playwright-core").exists() {
            let npm = Command::new("npm")
                .args(["ci", "--no-audit", "--no-fund"])
                .current_dir(&browser)
                .output()
                .expect("runs npm");
            assert!(
                npm.status.success(),
                "npm ci in tests/browser failed: {npm:?}"
            );
        }
        repo.join("web/dist")
    })
}

/// Runs the page driver with `args` into a fresh directory; its summary.
fn drive(test: &str, args: &[&str]) -> (PathBuf, serde_json::Value) {
    let dist = built_page();
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join(test);
    let _ = std::fs::remove_dir_all(&out);
    let script = Path::new(REPO).join("tests/browser/check_page.mjs");
    let run = Command::new("node")
        .arg(script)
        .args(["--dist", &dist.display().to_string()])
        .args(["--out", &out.display().to_string()])
        .args(args)
        .env("EPIGRAPH_CHROMIUM", chromium())
        .output()
        .expect("runs node");
    assert!(
        run.status.success(),
        "the page driver failed:\n{}\n{}",
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
    let summary = std::fs::read_to_string(out.join("summary.json")).expect("summary.json");
    (
        out,
        serde_json::from_str(&summary).expect("summary is JSON"),
    )
}

/// The page ran without a console error or an uncaught exception, at 160x90.
fn assert_clean(summary: &serde_json::Value) {
    assert_clean_at(summary, [160, 90]);
}

/// [`assert_clean`] of a page at `size`.
fn assert_clean_at(summary: &serde_json::Value, size: [u32; 2]) {
    assert_eq!(summary["state"], "running", "{summary:#}");
    assert_eq!(summary["final_state"], "running", "{summary:#}");
    let errors = summary["errors"].as_array().expect("errors");
    assert!(errors.is_empty(), "the page reported errors: {errors:#?}");
    assert_eq!(summary["size"], serde_json::json!(size), "{summary:#}");
}

/// `after` is below `most_db` PSNR from the page's first frame in `out`: `what` changed it.
fn assert_changed(out: &Path, after: &[u8], most_db: f64, what: &str) {
    let before = page_rgb(&out.join("frame.rgba"));
    let change = psnr(&before, after);
    eprintln!("before vs after {what}: {change:.2} dB");
    assert!(
        change < most_db,
        "{what} left the frame as it was: {change:.2} dB"
    );
}

/// The overlay shows what the scene and the variant decide as lines, not boxes, and the
/// other parameters in their stage's group (`epigraph_frame::controls`).
fn assert_parameters_grouped(summary: &serde_json::Value) {
    let strings = |key: &str| -> Vec<String> {
        summary[key]
            .as_array()
            .unwrap_or_else(|| panic!("{key}: {summary:#}"))
            .iter()
            .map(|v| v.as_str().unwrap_or_default().to_owned())
            .collect()
    };
    let facts = strings("facts");
    assert_eq!(facts.len(), 2, "{facts:?}");
    // The colonnade's medium, not an atmosphere; its one spot light: the light count and
    // masks, then the first one's kind.
    assert!(
        facts[0].starts_with(
            "the scene decides: atmosphere: no · lights: 1 · lights point: 1 · lights spot: 1"
        ),
        "{facts:?}"
    );
    assert!(
        facts[0].contains("point light: yes · spot light: yes"),
        "{facts:?}"
    );
    assert!(
        facts[1].starts_with("the variant decides: brute force: no · method: 0"),
        "{facts:?}"
    );
    let groups = strings("groups");
    assert_eq!(
        groups[..2],
        ["epipolar sampling", "min/max trees"],
        "{groups:?}"
    );
    let boxes = strings("boxes");
    assert!(boxes.contains(&"slices".to_owned()), "{boxes:?}");
    for decided in [
        "point_light",
        "shadow_casters",
        "use_trees",
        "method",
        "screen.w",
    ] {
        assert!(!boxes.contains(&decided.to_owned()), "{decided} has a box");
    }
}

/// RGB bytes of the page's RGBA readback.
fn page_rgb(path: &Path) -> Vec<u8> {
    let rgba = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    rgba.chunks(4).flat_map(|p| [p[0], p[1], p[2]]).collect()
}

/// `render`'s PNG of the page's scene, profile and size, with `extra` arguments.
fn native(test: &str, extra: &[&str]) -> Vec<u8> {
    native_of(test, Path::new(COLONNADE), extra)
}

/// The page's scene file, from the repository root.
const COLONNADE: &str = "graphs/scenes/spot_colonnade.ron";

/// [`native`] of the scene file `scene`.
fn native_of(test: &str, scene: &Path, extra: &[&str]) -> Vec<u8> {
    native_at(test, scene, SIZE, extra)
}

/// [`native_of`] at `size`.
fn native_at(test: &str, scene: &Path, size: &str, extra: &[&str]) -> Vec<u8> {
    let png = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("{test}.png"));
    let run = Command::new(env!("CARGO_BIN_EXE_epigraph"))
        .current_dir(REPO)
        .args(["render", "--scene", &scene.display().to_string()])
        .args(["--profile", "lavapipe", "--size", size])
        .args(["--out", &png.display().to_string()])
        .args(extra)
        .output()
        .expect("runs epigraph");
    assert!(run.status.success(), "render failed: {run:?}");
    let (w, h, pixels) = rgb(&png);
    assert_eq!(format!("{w}x{h}"), size);
    pixels
}

#[test]
fn the_page_renders_what_render_renders() {
    let (out, summary) = drive("web_render", &["--query", QUERY, "--frames", "4"]);
    assert_clean(&summary);
    let status = summary["status"].as_str().unwrap_or_default();
    assert!(status.contains("swiftshader"), "status: {status}");
    assert_parameters_grouped(&summary);
    let page = page_rgb(&out.join("frame.rgba"));
    let db = psnr(&page, &native("web_render_native", &[]));
    eprintln!("page vs render: {db:.2} dB");
    assert!(db >= SAME_IMAGE_DB, "page vs render: {db:.2} dB");
}

#[test]
fn the_valley_renders_as_render_does_and_its_time_of_day_slider_moves_the_sun_as_render_does() {
    let query = "scene=valley&profile=lavapipe&size=96x54";
    let args = ["--query", query, "--frames", "3", "--hours", "15"];
    let (out, summary) = drive("web_valley", &args);
    assert_clean_at(&summary, [96, 54]);
    assert_eq!(summary["sky_shown"], true, "{summary:#}");
    assert_eq!(summary["hours_shown"], "15.0", "{summary:#}");
    let valley = Path::new("graphs/scenes/valley.ron");
    let first = page_rgb(&out.join("frame.rgba"));
    let db = psnr(
        &first,
        &native_at("web_valley_native", valley, "96x54", &[]),
    );
    eprintln!("valley page vs render: {db:.2} dB");
    assert!(db >= SAME_IMAGE_DB, "valley page vs render: {db:.2} dB");
    // The same scene with its sun at 15 h, from the file's 17.75 h.
    let text = std::fs::read_to_string(Path::new(REPO).join(valley)).expect("the valley");
    let at_three = text.replacen("time_of_day: 17.75", "time_of_day: 15.0", 1);
    assert_ne!(
        at_three, text,
        "the valley's time_of_day line was not found"
    );
    let moved_scene = Path::new(env!("CARGO_TARGET_TMPDIR")).join("valley_15h.ron");
    std::fs::write(&moved_scene, at_three).expect("writes the moved scene");
    let moved = page_rgb(&out.join("hours.rgba"));
    assert_changed(&out, &moved, 30.0, "the slider");
    let db = psnr(
        &moved,
        &native_at("web_valley_15h", &moved_scene, "96x54", &[]),
    );
    eprintln!("valley page at 15 h vs render at 15 h: {db:.2} dB");
    assert!(
        db >= SAME_IMAGE_DB,
        "valley page at 15 h vs render: {db:.2} dB"
    );
}

#[test]
fn a_parameter_typed_into_the_overlay_changes_the_frame_as_render_does() {
    let args = ["--query", QUERY, "--frames", "4", "--edit", "slices=16"];
    let (out, summary) = drive("web_edit", &args);
    assert_clean(&summary);
    assert_eq!(summary["edited_box"], "16", "{summary:#}");
    let after = page_rgb(&out.join("edited.rgba"));
    // 16 slices instead of 128 moves the shafts' edges: a change far above rounding.
    assert_changed(&out, &after, 34.0, "the edit");
    let db = psnr(&after, &native("web_edit_native", &["--set", "slices=16"]));
    eprintln!("edited page vs render --set slices=16: {db:.2} dB");
    assert!(
        db >= SAME_IMAGE_DB,
        "edited page vs render --set slices=16: {db:.2} dB"
    );
}

#[test]
fn a_variant_picked_in_the_overlay_renders_what_render_does_for_it() {
    let args = [
        "--query",
        QUERY,
        "--frames",
        "4",
        "--pick",
        "variant=brute_force",
    ];
    let (out, summary) = drive("web_pick", &args);
    assert_clean(&summary);
    assert_eq!(summary["picked"], "brute_force", "{summary:#}");
    let picked = page_rgb(&out.join("picked.rgba"));
    let db = psnr(
        &picked,
        &native("web_pick_native", &["--variant", "brute_force"]),
    );
    eprintln!("picked brute_force vs render --variant brute_force: {db:.2} dB");
    assert!(db >= SAME_IMAGE_DB, "picked page vs render: {db:.2} dB");
    let epipolar = page_rgb(&out.join("frame.rgba"));
    assert_ne!(picked, epipolar, "the pick left the frame as it was");
}

#[test]
fn a_drag_on_the_canvas_turns_the_camera() {
    let args = ["--query", QUERY, "--frames", "3", "--drag", "60"];
    let (out, summary) = drive("web_drag", &args);
    assert_clean(&summary);
    let after = page_rgb(&out.join("dragged.rgba"));
    // 60 pixels of drag turn the view by 0.24 radians: most of the frame moves.
    assert_changed(&out, &after, 25.0, "the drag");
}

/// A summary's `[x, y, z]` under `key`.
fn vec3(summary: &serde_json::Value, key: &str) -> Vec<f64> {
    summary[key]
        .as_array()
        .unwrap_or_else(|| panic!("no {key} in {summary:#}"))
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

#[test]
fn a_shift_drag_on_the_canvas_moves_the_light_as_the_window_viewer_does() {
    let args = [
        "--query", QUERY, "--frames", "3", "--drag", "60", "--shift", "1",
    ];
    let (out, summary) = drive("web_light_drag", &args);
    assert_clean(&summary);
    // The window viewer's move for the same drag: the colonnade's fly speed is a tenth of its
    // 60 m far plane, so 60 pixels carry the spot light 3.6 m across the ground.
    let path = Path::new(REPO).join(COLONNADE);
    let scene = epigraph_scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let mut moved = scene.light;
    drag_light(&mut moved, 60.0, 0.0, initial_speed(&scene.camera));
    let (from, to) = (scene.light.kind.position(), moved.kind.position());
    let (from, to) = (from.expect("a spot light"), to.expect("a spot light"));
    assert!((to.x - from.x - 3.6).abs() < 1e-9, "{from} -> {to}");
    assert_eq!(
        vec3(&summary, "light_before"),
        from.to_array(),
        "{summary:#}"
    );
    let after = vec3(&summary, "light_after");
    let off = after.iter().zip(to.to_array()).map(|(a, b)| (a - b).abs());
    assert!(off.fold(0.0, f64::max) < 1e-9, "{after:?} against {to}");
    // The page's frame is render's with the light moved there.
    let text = std::fs::read_to_string(&path).expect("the scene file");
    let (position, target) = ("position: (0.0, 9.0, -9.0),", "target: (0.0, 0.0, 5.0),");
    assert!(
        text.contains(position) && text.contains(target),
        "the light's lines moved"
    );
    let edited = text
        .replacen(position, &format!("position: ({}, 9.0, -9.0),", to.x), 1)
        .replacen(target, &format!("target: ({}, 0.0, 5.0),", to.x), 1);
    let moved_file = Path::new(env!("CARGO_TARGET_TMPDIR")).join("web_light_drag.ron");
    std::fs::write(&moved_file, edited).expect("writes the moved scene");
    let dragged = page_rgb(&out.join("dragged.rgba"));
    let db = psnr(
        &dragged,
        &native_of("web_light_drag_native", &moved_file, &[]),
    );
    eprintln!("page after the light drag vs render of the moved light: {db:.2} dB");
    assert!(
        db >= SAME_IMAGE_DB,
        "page vs render of the moved light: {db:.2} dB"
    );
    assert_changed(&out, &dragged, SAME_IMAGE_DB, "the light drag");
}

/// The `at` of every light in the summary's light list under `key` (`lights()`).
fn lights_at(summary: &serde_json::Value, key: &str) -> Vec<[f64; 3]> {
    let list = summary[key]
        .as_array()
        .unwrap_or_else(|| panic!("no {key} in {summary:#}"));
    list.iter()
        .map(|light| {
            let at = light["at"].as_array().expect("at");
            [0, 1, 2].map(|i| at[i].as_f64().expect("a number"))
        })
        .collect()
}

#[test]
fn a_light_selected_in_the_list_is_the_one_a_shift_drag_moves() {
    // The three-light room (sun, lamp, spot) small: SwiftShader renders three lights slowly.
    let query = "scene=three_lights&profile=lavapipe&size=64x36";
    let args = [
        "--query", query, "--frames", "3", "--select", "1", "--drag", "40", "--shift", "1",
    ];
    let (out, summary) = drive("web_select_light", &args);
    assert_clean_at(&summary, [64, 36]);
    assert_eq!(summary["selected"], serde_json::json!(["1"]), "{summary:#}");
    // The window viewer's move of the lamp for the same drag: 40 pixels at a tenth of the
    // room's 30 m far plane carry it 1.2 m across.
    let path = Path::new(REPO).join("graphs/scenes/three_lights.ron");
    let scene = epigraph_scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let lamp = scene.more_lights[0];
    let mut moved = lamp;
    drag_light(&mut moved, 40.0, 0.0, initial_speed(&scene.camera));
    let (from, to) = (lamp.kind.position(), moved.kind.position());
    let (from, to) = (from.expect("a point light"), to.expect("a point light"));
    let (before, after) = (
        lights_at(&summary, "lights_before"),
        lights_at(&summary, "lights_after"),
    );
    assert_eq!(before.len(), 3, "{summary:#}");
    assert_eq!(before[1], from.to_array(), "{summary:#}");
    let off = after[1]
        .iter()
        .zip(to.to_array())
        .map(|(a, b)| (a - b).abs());
    assert!(
        off.fold(0.0, f64::max) < 1e-9,
        "{:?} against {to}",
        after[1]
    );
    assert_eq!(
        vec3(&summary, "light_after"),
        after[1].to_vec(),
        "{summary:#}"
    );
    // The sun and the spot stayed.
    assert_eq!((after[0], after[2]), (before[0], before[2]), "{summary:#}");
    // The page's frame is render's with the lamp moved there.
    let text = std::fs::read_to_string(&path).expect("the scene file");
    let (position, target) = ("position: (0.3, 2.8, 0.3),", "target: (-3.5, 0.8, -1.5),");
    assert!(
        text.contains(position) && text.contains(target),
        "the lamp's lines moved"
    );
    let by = to.x - from.x;
    let edited = text
        .replacen(position, &format!("position: ({:?}, 2.8, 0.3),", to.x), 1)
        .replacen(target, &format!("target: ({:?}, 0.8, -1.5),", -3.5 + by), 1);
    let moved_file = Path::new(env!("CARGO_TARGET_TMPDIR")).join("web_select_light.ron");
    std::fs::write(&moved_file, edited).expect("writes the moved scene");
    let dragged = page_rgb(&out.join("dragged.rgba"));
    let native = native_at("web_select_light_native", &moved_file, "64x36", &[]);
    let db = psnr(&dragged, &native);
    eprintln!("page after the lamp's drag vs render of the moved lamp: {db:.2} dB");
    assert!(
        db >= SAME_IMAGE_DB,
        "page vs render of the moved lamp: {db:.2} dB"
    );
    assert_changed(&out, &dragged, SAME_IMAGE_DB, "the lamp's drag");
}

/// The page opened with `query` stopped, showing an error with every one of `parts`, and
/// wrote the same text with one `console.error`.
fn assert_stops_with(test: &str, query: &str, parts: &[&str]) {
    let args = ["--query", QUERY, "--frames", "1", "--broken", query];
    let (_, summary) = drive(test, &args);
    let broken = &summary["broken"];
    assert_eq!(broken["state"], "failed", "{summary:#}");
    assert_eq!(broken["shown"], true, "the error is not shown: {summary:#}");
    let text = broken["text"].as_str().unwrap_or_default();
    for part in parts {
        assert!(
            text.contains(part),
            "{part:?} not in the page's error: {text}"
        );
    }
    let console = broken["errors"].as_array().expect("errors");
    assert_eq!(console.len(), 1, "{console:#?}");
    assert!(
        console[0].as_str().unwrap_or_default().contains(text),
        "the console does not carry the page's error: {console:#?}"
    );
}

#[test]
fn a_graph_needing_a_feature_the_browser_lacks_says_so_on_the_page_and_console() {
    assert_stops_with(
        "web_missing_feature",
        "graph=graphs/checks/line_mode.ron",
        &[
            "graphs/checks/line_mode.ron:6:16:",
            "needs the feature `polygon_mode_line`",
            "swiftshader",
            "first pass is `fill`",
        ],
    );
}

#[test]
fn a_malformed_page_option_is_named_on_the_page_and_console() {
    assert_stops_with(
        "web_bad_option",
        "size=160by90",
        &["size: expected WIDTHxHEIGHT", "got `160by90`"],
    );
}

// The reprojected froxel grid blends each frame with the previous ones through the host's
// history block: the page's frame after 20 frames is render's 20th, not the plain grid's
// first (measured: 57.4 dB against the first, 48.1 against the second).
#[test]
fn the_reprojected_grid_accumulates_in_the_page_as_natively() {
    let query = format!("{QUERY}&variant=froxel_temporal");
    let (out, summary) = drive("web_temporal", &["--query", &query, "--frames", "20"]);
    assert_clean(&summary);
    let page = page_rgb(&out.join("frame.rgba"));
    let reprojected = ["--variant", "froxel_temporal", "--frames", "20"];
    let settled = psnr(&page, &native("web_temporal_native", &reprojected));
    let plain = psnr(
        &page,
        &native("web_temporal_plain", &["--variant", "froxel"]),
    );
    eprintln!(
        "page vs render, 20 reprojected frames: {settled:.2} dB; vs the plain grid: {plain:.2} dB"
    );
    assert!(
        settled >= SAME_IMAGE_DB && settled > plain + 3.0,
        "page vs 20 reprojected frames {settled:.2} dB, vs the plain grid {plain:.2} dB"
    );
}
