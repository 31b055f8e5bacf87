//! Script steps that move the camera and the light render what `render` renders for a
//! scene file with that camera or light, a debug view step shows what `debug-views` writes,
//! and a scene edit reloads the scene while the viewer runs.

mod view_support;

use std::path::Path;
use view_support::{
    assert_success, copied_root, psnr, render, rgb, run_in, script, stderr, view, SIZE,
};

const SCENE: &str = "graphs/scenes/spot_colonnade.ron";

/// A copy of the scene with `find` replaced by `replace`, beside it.
fn variant_scene(dir: &Path, name: &str, find: &str, replace: &str) -> String {
    let text = std::fs::read_to_string(dir.join(SCENE)).expect("scene");
    assert!(text.contains(find), "{find} not in the scene");
    let path = format!("graphs/scenes/{name}.ron");
    std::fs::write(dir.join(&path), text.replacen(find, replace, 1)).expect("writes");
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
        "moved_camera",
        "position: (0.0, 2.0, 14.0),\n        target: (0.0, 3.5, 0.0),",
        "position: (1.0, 2.5, 18.0),\n        target: (0.0, 3.0, 0.0),",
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
