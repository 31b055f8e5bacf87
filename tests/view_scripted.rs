//! Script steps that move the camera and the light render what `render` renders for a
//! scene file with that camera or light (also a selected light of several, and a spot moved
//! out of the view, which compiles the plan again without it), a debug view step shows what
//! `debug-views` writes, and a scene edit reloads the scene while the viewer runs.

mod view_support;

use epigraph_scene::light::{Light, LightKind};
use std::path::Path;
use view_support::{
    assert_success, copied_root, on_copy, psnr, render, render_at, rgb, run_in, script, stderr,
    view, SIZE,
};

const SCENE: &str = "graphs/scenes/spot_colonnade.ron";

/// A copy of the scene file `from` with each `(find, replace)` applied once, beside it.
fn variant_scene<S: AsRef<str>>(dir: &Path, from: &str, name: &str, edits: &[(S, S)]) -> String {
    let mut text = std::fs::read_to_string(dir.join(from)).expect("scene");
    for (find, replace) in edits {
        let (find, replace) = (find.as_ref(), replace.as_ref());
        assert!(text.contains(find), "{find} not in {from}");
        text = text.replacen(find, replace, 1);
    }
    let path = format!("graphs/scenes/{name}.ron");
    std::fs::write(dir.join(&path), text).expect("writes");
    path
}

#[test]
fn camera_and_light_steps_render_what_the_moved_scene_renders() {
    let dir = copied_root("view_camera_light");
    script(
        &dir,
        "(steps: [
            (frame: 2, do: Camera(position: (1.0, 2.5, 18.0), target: (0.0, 3.0, 0.0))),
            (frame: 4, do: Screenshot(\"out/camera.png\")),
            (frame: 4, do: MoveLight(by: (2.0, 0.0, 0.0))),
            (frame: 6, do: Screenshot(\"out/light.png\")),
        ])",
    );
    let out = view(&dir, &["--scene", SCENE, "--script", "script.ron"]);
    assert_success(&out);
    let camera = variant_scene(
        &dir,
        SCENE,
        "moved_camera",
        &[(
            "position: (0.0, 2.0, 14.0),\n        target: (0.0, 3.5, 0.0),",
            "position: (1.0, 2.5, 18.0),\n        target: (0.0, 3.0, 0.0),",
        )],
    );
    render(&dir, &camera, "out/camera_render.png");
    let both = std::fs::read_to_string(dir.join(&camera)).expect("scene");
    let light = "graphs/scenes/moved_light.ron";
    let moved = both.replacen(
        "position: (0.0, 9.0, -9.0),\n        target: (0.0, 0.0, 5.0),",
        "position: (2.0, 9.0, -9.0),\n        target: (2.0, 0.0, 5.0),",
        1,
    );
    assert_ne!(moved, both, "the light's lines were not found");
    std::fs::write(dir.join(light), moved).expect("writes");
    render(&dir, light, "out/light_render.png");
    let original = {
        render(&dir, SCENE, "out/original.png");
        rgb(&dir.join("out/original.png")).2
    };
    for (viewed, rendered) in [
        ("out/camera.png", "out/camera_render.png"),
        ("out/light.png", "out/light_render.png"),
    ] {
        let (_, _, v) = rgb(&dir.join(viewed));
        let (_, _, r) = rgb(&dir.join(rendered));
        let db = psnr(&v, &r);
        assert!(db >= 40.0, "{viewed}: PSNR {db:.2} dB against {rendered}");
        // The move changed the picture: the match is not the unmoved frame's.
        assert!(psnr(&v, &original) < 40.0, "{viewed} looks unmoved");
    }
}

#[test]
fn a_scene_edit_while_running_reloads_the_scene() {
    let dir = copied_root("view_scene_edit");
    script(
        &dir,
        &format!(
            "(steps: [
                (frame: 2, do: Screenshot(\"out/before.png\")),
                (frame: 2, do: Edit(file: {SCENE:?}, find: \"intensity: 900.0\", replace: \"intensity: 2700.0\")),
                (frame: 4, do: Screenshot(\"out/after.png\")),
            ])"
        ),
    );
    let out = view(&dir, &["--scene", SCENE, "--script", "script.ron"]);
    assert_success(&out);
    assert!(
        stderr(&out).contains("reloaded scene in"),
        "{}",
        stderr(&out)
    );
    let (_, _, before) = rgb(&dir.join("out/before.png"));
    let (_, _, after) = rgb(&dir.join("out/after.png"));
    let sum = |v: &[u8]| v.iter().map(|&x| u64::from(x)).sum::<u64>();
    assert!(
        before.iter().zip(&after).all(|(b, a)| a >= b),
        "a pixel got darker"
    );
    assert!(sum(&after) > sum(&before) + sum(&before) / 10);
}

#[test]
fn a_debug_view_step_shows_what_debug_views_writes() {
    let dir = copied_root("view_debug_view");
    script(
        &dir,
        "(steps: [
            (frame: 2, do: DebugView(Some(\"samples\"))),
            (frame: 4, do: Screenshot(\"out/samples.png\")),
            (frame: 4, do: DebugView(Some(\"fixup_mask\"))),
            (frame: 6, do: Screenshot(\"out/fixup.png\")),
        ])",
    );
    let out = view(&dir, &["--scene", SCENE, "--script", "script.ron"]);
    assert_success(&out);
    let views = run_in(
        &dir,
        &[
            "debug-views",
            "--scene",
            SCENE,
            "--profile",
            "lavapipe",
            "--profiles",
            "graphs/profiles.ron",
            "--size",
            SIZE,
            "--out",
            "out/views",
        ],
    );
    assert_success(&views);
    for (viewed, written) in [
        ("out/samples.png", "out/views/samples_screen.png"),
        ("out/fixup.png", "out/views/fixup_mask.png"),
    ] {
        let (_, _, v) = rgb(&dir.join(viewed));
        let (_, _, w) = rgb(&dir.join(written));
        let db = psnr(&v, &w);
        assert!(db >= 40.0, "{viewed}: PSNR {db:.2} dB against {written}");
    }
}

/// The three-light room (sun, lamp, spot), at a size lavapipe renders three lights quickly.
const THREE_LIGHTS: &str = "graphs/scenes/three_lights.ron";
const SMALL: &str = "64x36";

fn add(v: [f64; 3], by: [f64; 3]) -> [f64; 3] {
    [v[0] + by[0], v[1] + by[1], v[2] + by[2]]
}

/// A point or spot light's position.
fn at(light: &Light) -> [f64; 3] {
    light.kind.position().expect("a placed light").to_array()
}

/// The scene file's `position` and `target` lines of a point or spot light, as `(find,
/// replace)` edits moving both by `by` (every digit written, so the file reads back the
/// same numbers).
fn moved_lines(light: &Light, by: [f64; 3]) -> Vec<(String, String)> {
    let (LightKind::Point { target, .. } | LightKind::Spot { target, .. }) = light.kind else {
        panic!("a placed light");
    };
    let line = |key: &str, v: [f64; 3]| format!("{key}: ({:?}, {:?}, {:?}),", v[0], v[1], v[2]);
    [("position", at(light)), ("target", target.to_array())]
        .into_iter()
        .map(|(key, v)| (line(key, v), line(key, add(v, by))))
        .collect()
}

#[test]
fn a_selected_light_moves_alone_and_a_spot_moved_out_of_view_leaves_the_plan() {
    let dir = copied_root("view_select_light");
    script(
        &dir,
        "(steps: [
    (frame: 2, do: Screenshot(\"out/before.png\")),
    (frame: 2, do: SelectLight(1)),
    (frame: 2, do: MoveLight(by: (-2.0, 0.0, 0.0))),
    (frame: 4, do: Screenshot(\"out/lamp.png\")),
    (frame: 4, do: SelectLight(2)),
    (frame: 4, do: MoveLight(by: (0.0, -40.0, 0.0))),
    (frame: 6, do: Screenshot(\"out/spot.png\")),
])",
    );
    let args = ["--scene", THREE_LIGHTS, "--script", "script.ron"];
    let out = on_copy(&dir, "view", SMALL, &args);
    assert_success(&out);
    let log = stderr(&out);
    let scene = epigraph_scene::load(&dir.join(THREE_LIGHTS)).unwrap_or_else(|e| panic!("{e}"));
    let (sun, lamp, spot) = (scene.light, scene.more_lights[0], scene.more_lights[1]);
    let (lamp_by, spot_by) = ([-2.0, 0.0, 0.0], [0.0, -40.0, 0.0]);
    // The driver's scene after each move, as the step logs it: the selected light moved by
    // exactly the step's vector, the others where the file puts them.
    let sun_line = format!(
        "light 0 directional towards {:?}",
        sun.kind.axis().to_array()
    );
    let lamp_line = format!("light 1 point at {:?}", add(at(&lamp), lamp_by));
    for expected in [
        "script.ron:3:5: selected light 1 (point)".to_owned(),
        format!(
            "script.ron:4:5: {sun_line}; {lamp_line}; light 2 spot at {:?}",
            at(&spot)
        ),
        "script.ron:6:5: selected light 2 (spot)".to_owned(),
        // The spot below the floor, pointing down, lights nothing in view: the plan is
        // compiled again for two lights.
        "plan (moved view: `lights` 3 -> 2)".to_owned(),
        format!(
            "script.ron:7:5: {sun_line}; {lamp_line}; light 2 spot at {:?}",
            add(at(&spot), spot_by)
        ),
    ] {
        assert!(log.contains(&expected), "{expected:?} not in:\n{log}");
    }
    // The frames are render's of scene files with the lights moved there.
    let lamp_edits = moved_lines(&lamp, lamp_by);
    let both_edits = [lamp_edits.clone(), moved_lines(&spot, spot_by)].concat();
    let lamp_file = variant_scene(&dir, THREE_LIGHTS, "moved_lamp", &lamp_edits);
    let both_file = variant_scene(&dir, THREE_LIGHTS, "moved_lamp_and_spot", &both_edits);
    render_at(&dir, &lamp_file, SMALL, "out/lamp_render.png");
    render_at(&dir, &both_file, SMALL, "out/spot_render.png");
    let image = |name: &str| rgb(&dir.join(name)).2;
    let (before, lamp_shot) = (image("out/before.png"), image("out/lamp.png"));
    for (shot, rendered, unmoved) in [
        ("out/lamp.png", "out/lamp_render.png", &before),
        ("out/spot.png", "out/spot_render.png", &lamp_shot),
    ] {
        let pixels = image(shot);
        let db = psnr(&pixels, &image(rendered));
        let moved = psnr(&pixels, unmoved);
        eprintln!("{shot}: {db:.2} dB against {rendered}, {moved:.2} dB against the frame before");
        assert!(db >= 40.0, "{shot}: PSNR {db:.2} dB against {rendered}");
        assert!(
            moved < 40.0,
            "{shot} looks as before its move ({moved:.2} dB)"
        );
    }
}
