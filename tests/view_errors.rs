//! Bad viewer input fails with a positioned message and exit code 1: a script that does not
//! parse or sets a time of day outside the day (before any window opens), a step naming an
//! unknown variant or a light the scene lacks, a time of day for a scene without an
//! atmosphere, an edit whose text is not in the file, and a screenshot that cannot be
//! written. A parameter the graph rejects is reported at its step and leaves the last good
//! frame running.

mod view_support;

use view_support::{copied_root, script, stderr, view};

const SCENE: &str = "graphs/scenes/spot_colonnade.ron";

/// Runs the script `text` and returns stderr after checking the run failed with exit code 1.
fn failing(test: &str, text: &str, extra: &[&str]) -> String {
    let dir = copied_root(test);
    script(&dir, text);
    let mut args = vec!["--scene", SCENE, "--script", "script.ron"];
    args.extend_from_slice(extra);
    let out = view(&dir, &args);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    stderr(&out)
}

#[test]
fn a_misspelt_step_is_an_error_at_its_line() {
    let log = failing(
        "view_error_parse",
        "(steps: [\n    (frame: 1, do: Screenshot(\"a.png\")),\n    (frame: 2, do: Resise(8, 4)),\n])",
        &[],
    );
    assert!(log.starts_with("script.ron:3:"), "{log}");
    assert!(!log.contains("plan ("), "a window opened:\n{log}");
}

#[test]
fn a_time_of_day_outside_the_day_is_an_error_at_its_value() {
    let log = failing(
        "view_error_hours",
        "(steps: [\n    (frame: 1, do: Screenshot(\"a.png\")),\n    (frame: 2, do: TimeOfDay(25.0)),\n])",
        &[],
    );
    assert!(
        log.starts_with("script.ron:3:30: time of day 25 hours is outside [0, 24]"),
        "{log}"
    );
    assert!(!log.contains("plan ("), "a window opened:\n{log}");
}

#[test]
fn a_time_of_day_for_a_scene_without_an_atmosphere_is_an_error_at_its_step() {
    let log = failing(
        "view_error_no_sky",
        "(steps: [\n    (frame: 1, do: TimeOfDay(12.0)),\n])",
        &[],
    );
    assert!(
        log.contains(
            "script.ron:2:5: the moved view: the scene's medium is not an atmosphere: it has \
             no time of day"
        ),
        "{log}"
    );
}

#[test]
fn an_unknown_variant_is_an_error_at_its_step() {
    let log = failing(
        "view_error_variant",
        "(steps: [\n    (frame: 1, do: Variant(\"epipolr\")),\n])",
        &[],
    );
    assert!(
        log.contains("script.ron:2:5: unknown variant `epipolr`"),
        "{log}"
    );
}

#[test]
fn a_light_the_scene_lacks_is_an_error_at_its_step() {
    // The colonnade has one light: 0 is the only one to select.
    let log = failing(
        "view_error_light",
        "(steps: [\n    (frame: 1, do: SelectLight(0)),\n    (frame: 1, do: SelectLight(1)),\n])",
        &[],
    );
    assert!(
        log.contains("script.ron:3:5: no light 1: the scene has 1 light (0)"),
        "{log}"
    );
}

#[test]
fn an_edit_whose_text_is_missing_is_an_error_at_its_step() {
    let log = failing(
        "view_error_edit",
        "(steps: [\n    (frame: 1, do: Edit(file: \"shaders/tonemap.wgsl\", find: \"no such text\", replace: \"x\")),\n])",
        &[],
    );
    assert!(
        log.contains("script.ron:2:5: \"no such text\" is not in"),
        "{log}"
    );
}

#[test]
fn a_screenshot_that_cannot_be_written_fails_the_run() {
    // A directory cannot be made under a regular file.
    let log = failing(
        "view_error_write",
        "(steps: [\n    (frame: 1, do: Screenshot(\"script.ron/shot.png\")),\n])",
        &[],
    );
    assert!(log.contains("script.ron:2:5:"), "{log}");
    assert!(log.contains("cannot create the directory"), "{log}");
}

#[test]
fn a_parameter_out_of_range_is_reported_at_its_step_and_the_run_goes_on() {
    let dir = copied_root("view_error_set");
    script(
        &dir,
        "(steps: [\n    (frame: 1, do: Screenshot(\"out/before.png\")),\n    (frame: 1, do: Set(name: \"slices\", value: -5)),\n    (frame: 3, do: Screenshot(\"out/after.png\")),\n])",
    );
    let out = view(&dir, &["--scene", SCENE, "--script", "script.ron"]);
    let log = stderr(&out);
    assert!(out.status.success(), "{log}");
    assert!(
        log.contains("script.ron:3:5: parameter `slices` is -5 (set)"),
        "{log}"
    );
    let read = |name: &str| std::fs::read(dir.join(name)).expect("screenshot");
    assert_eq!(read("out/before.png"), read("out/after.png"));
}
