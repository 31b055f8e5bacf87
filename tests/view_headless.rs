//! `epigraph view` in a window (Xvfb when no display is set): its screenshot is `render`'s
//! image, live shader and graph edits reload while it runs, broken edits (a pass shader, an
//! include, the graph) keep the last good frame and report where they are broken, the window
//! composes frame and overlay, and resizes and variant switches allocate what the plan says.

mod view_support;

use epigraph_frame::{FrameSpec, Variant};
use epigraph_graph::ParamSet;
use std::path::Path;
use view_support::{
    assert_success, copied_root, on_copy, position_after, psnr, render, rgb, script, stderr, view,
};

const SCENE: &str = "graphs/scenes/spot_colonnade.ron";

/// The tonemap line a shader edit changes.
const TONEMAP_LINE: &str = "return vec4(x / (vec3(1.0) + x), 1.0);";

#[test]
fn a_screenshot_after_some_frames_is_the_image_render_writes() {
    let dir = copied_root("view_equals_render");
    let out = view(
        &dir,
        &[
            "--scene",
            SCENE,
            "--frames",
            "4",
            "--screenshot",
            "out/view.png",
        ],
    );
    assert_success(&out);
    render(&dir, SCENE, "out/render.png");
    let (vw, vh, viewed) = rgb(&dir.join("out/view.png"));
    let (rw, rh, rendered) = rgb(&dir.join("out/render.png"));
    assert_eq!((vw, vh), (rw, rh));
    let db = psnr(&viewed, &rendered);
    assert!(db >= 40.0, "PSNR {db:.2} dB against render");
    // The image is a lit frame, not a blank one both could agree on.
    assert!(viewed.iter().any(|&v| v > 32), "the screenshot is dark");
}

#[test]
fn a_shader_edit_while_running_shows_in_a_later_frame() {
    let dir = copied_root("view_shader_edit");
    let halved = "return vec4(0.5 * x / (vec3(1.0) + x), 1.0);";
    let steps = format!(
        "(steps: [
            (frame: 2, do: Screenshot(\"out/before.png\")),
            (frame: 2, do: Edit(file: \"shaders/tonemap.wgsl\", find: {TONEMAP_LINE:?}, replace: {halved:?})),
            (frame: 4, do: Screenshot(\"out/after.png\")),
        ])"
    );
    script(&dir, &steps);
    let out = view(&dir, &["--scene", SCENE, "--script", "script.ron"]);
    assert_success(&out);
    assert!(
        stderr(&out).contains("reloaded shaders in"),
        "{}",
        stderr(&out)
    );
    let (_, _, before) = rgb(&dir.join("out/before.png"));
    let (_, _, after) = rgb(&dir.join("out/after.png"));
    // Half the tone-mapped value: never brighter, and darker overall by a clear margin.
    assert!(before.iter().zip(&after).all(|(b, a)| a <= b));
    let sum = |v: &[u8]| v.iter().map(|&x| u64::from(x)).sum::<u64>();
    assert!(
        (sum(&after) as f64) < 0.85 * sum(&before) as f64,
        "after {} vs before {}",
        sum(&after),
        sum(&before)
    );
}

/// Runs a script that screenshots, breaks `file` by replacing `find` with `broken`,
/// screenshots, restores it and screenshots again; returns stderr after checking the three
/// images: the broken edit keeps the last good frame, the fix runs again.
fn broken_edit(test: &str, file: &str, find: &str, broken: &str) -> (std::path::PathBuf, String) {
    let dir = copied_root(test);
    let steps = format!(
        "(steps: [
            (frame: 2, do: Screenshot(\"out/good.png\")),
            (frame: 2, do: Edit(file: {file:?}, find: {find:?}, replace: {broken:?})),
            (frame: 4, do: Screenshot(\"out/broken.png\")),
            (frame: 4, do: Edit(file: {file:?}, find: {broken:?}, replace: {find:?})),
            (frame: 6, do: Screenshot(\"out/fixed.png\")),
        ])"
    );
    script(&dir, &steps);
    // Broken again after the run, to read the error's position off the file.
    let out = view(&dir, &["--scene", SCENE, "--script", "script.ron"]);
    assert_success(&out);
    let good = rgb(&dir.join("out/good.png"));
    assert_eq!(
        good,
        rgb(&dir.join("out/broken.png")),
        "the broken edit changed the frame"
    );
    assert_eq!(
        good,
        rgb(&dir.join("out/fixed.png")),
        "the fixed file does not render as before"
    );
    let path = dir.join(file);
    let text = std::fs::read_to_string(&path).expect("reads");
    std::fs::write(&path, text.replacen(find, broken, 1)).expect("writes");
    (dir, stderr(&out))
}

#[test]
fn a_wgsl_syntax_error_keeps_the_last_good_frame_and_says_where() {
    let (dir, log) = broken_edit(
        "view_broken_wgsl",
        "shaders/tonemap.wgsl",
        "fn reinhard(",
        "fn reinhard((",
    );
    let at = position_after(
        &dir.join("shaders/tonemap.wgsl"),
        "fn reinhard(",
        "tonemap.wgsl",
    );
    assert!(log.contains("reload of shaders failed"), "{log}");
    assert!(log.contains(&at), "no {at} in:\n{log}");
    assert!(
        log.contains("reloaded shaders in"),
        "the fix was not reloaded:\n{log}"
    );
}

#[test]
fn a_broken_include_keeps_the_last_good_frame_and_says_where() {
    let (dir, log) = broken_edit(
        "view_broken_include",
        "shaders/common/medium.wgsl",
        "const PI: f32",
        "const PI:: f32",
    );
    let at = position_after(
        &dir.join("shaders/common/medium.wgsl"),
        "const PI:",
        "common/medium.wgsl",
    );
    assert!(log.contains("reload of shaders failed"), "{log}");
    assert!(log.contains(&at), "no {at} in:\n{log}");
}

#[test]
fn a_ron_typo_in_the_graph_keeps_the_last_good_frame_and_says_where() {
    let (dir, log) = broken_edit(
        "view_broken_graph",
        "graphs/frame.ron",
        "version: 1,",
        "version: 1,,",
    );
    let at = position_after(
        &dir.join("graphs/frame.ron"),
        "version: 1,",
        "graphs/frame.ron",
    );
    assert!(log.contains("reload of graph failed"), "{log}");
    assert!(log.contains(&at), "no {at} in:\n{log}");
    assert!(
        log.contains("reloaded graph in"),
        "the fix was not reloaded:\n{log}"
    );
}

/// Bytes the plan allocates for the scene at `size` with `variant` under the lavapipe
/// profile, compiled here on its own.
fn planned_bytes(dir: &Path, size: [u32; 2], variant: &str) -> u64 {
    let scene = epigraph_scene::load(&dir.join(SCENE)).expect("scene");
    let params = ParamSet::profile(&dir.join("graphs/profiles.ron"), "lavapipe")
        .expect("profile")
        .with("screen.w", f64::from(size[0]))
        .with("screen.h", f64::from(size[1]));
    let spec = FrameSpec {
        params,
        ..FrameSpec::new(dir, Variant::by_name(variant).expect("variant"))
    };
    spec.compile(&scene)
        .expect("compiles")
        .memory
        .allocated_bytes
}

/// The allocated bytes the viewer reported for `size` and `variant`.
fn reported_bytes(log: &str, size: [u32; 2], variant: &str) -> Vec<u64> {
    let key = format!("{}x{} {variant} ", size[0], size[1]);
    log.lines()
        .filter(|l| l.starts_with("plan (") && l.contains(&key))
        .filter_map(|l| l.split(": allocated ").nth(1))
        .filter_map(|rest| rest.split(' ').next()?.parse().ok())
        .collect()
}

#[test]
fn a_resize_and_a_variant_switch_allocate_what_the_plan_says() {
    let dir = copied_root("view_resize_variant");
    script(
        &dir,
        "(steps: [
            (frame: 2, do: Resize(200, 120)),
            (frame: 4, do: Variant(\"brute_force\")),
            (frame: 6, do: Screenshot(\"out/brute.png\")),
        ])",
    );
    let out = view(&dir, &["--scene", SCENE, "--script", "script.ron"]);
    assert_success(&out);
    let log = stderr(&out);
    assert!(!log.contains("failed"), "{log}");
    let cases = [
        ([160, 90], "epipolar"),
        ([200, 120], "epipolar"),
        ([200, 120], "brute_force"),
    ];
    let mut seen = Vec::new();
    for (size, variant) in cases {
        let expected = planned_bytes(&dir, size, variant);
        let reported = reported_bytes(&log, size, variant);
        assert_eq!(reported, vec![expected], "{size:?} {variant}:\n{log}");
        seen.push(expected);
    }
    // Each change moved the figure: the plan really was compiled again.
    assert!(seen[0] != seen[1] && seen[1] != seen[2], "{seen:?}");
    assert_eq!(rgb(&dir.join("out/brute.png")).0, 200);
}

#[test]
fn the_window_shows_the_frame_and_the_overlay_over_it() {
    let dir = copied_root("view_overlay");
    let size = "480x270";
    let shot = |overlay: bool, out: &str| {
        let mut args = vec!["--scene", SCENE, "--frames", "3", "--screenshot", out];
        if overlay {
            args.push("--overlay");
        }
        assert_success(&on_copy(&dir, "view", size, &args));
        rgb(&dir.join(out))
    };
    let (w, h, plain) = shot(false, "out/plain.png");
    let (ow, oh, composed) = shot(true, "out/overlay.png");
    assert_eq!((w, h), (ow, oh));
    // Columns in the overlay window's strip (its default place, 8 points from the left) and
    // those right of it, where the window shows the blitted frame alone.
    let columns = |image: &[u8], xs: std::ops::Range<u32>| -> Vec<u8> {
        (0..h)
            .flat_map(|y| xs.clone().map(move |x| ((y * w + x) * 3) as usize))
            .flat_map(|i| image[i..i + 3].to_vec())
            .collect()
    };
    let right = 400..w;
    let db = psnr(&columns(&plain, right.clone()), &columns(&composed, right));
    assert!(db >= 40.0, "the blitted frame is {db:.2} dB from the PNG");
    let left = 10..300;
    let db = psnr(&columns(&plain, left.clone()), &columns(&composed, left));
    assert!(db < 30.0, "no overlay drawn over the frame ({db:.2} dB)");
}

#[test]
fn a_profile_edit_while_running_compiles_the_plan_the_edited_profile_gives() {
    let dir = copied_root("view_profile_edit");
    let (find, replace) = ("\"shadow.size\": 256", "\"shadow.size\": 512");
    script(
        &dir,
        &format!(
            "(steps: [
                (frame: 2, do: Edit(file: \"graphs/profiles.ron\", find: {find:?}, replace: {replace:?})),
                (frame: 3, do: Screenshot(\"out/after.png\")),
            ])"
        ),
    );
    let before = planned_bytes(&dir, [160, 90], "epipolar");
    let out = view(&dir, &["--scene", SCENE, "--script", "script.ron"]);
    assert_success(&out);
    let log = stderr(&out);
    assert!(log.contains("reloaded profiles in"), "{log}");
    let after = planned_bytes(&dir, [160, 90], "epipolar");
    assert_ne!(before, after, "the edit did not change the plan");
    assert_eq!(
        reported_bytes(&log, [160, 90], "epipolar"),
        vec![before, after],
        "{log}"
    );
}
