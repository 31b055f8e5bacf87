//! The `shadow_casters` scene fact: 1 for a scene with something to shadow its light, 0 with
//! no primitives and no glass or with `casts_shadows: false`, which glass makes an error at
//! its position.

use epigraph_scene::params::graph_params;
use epigraph_scene::{load, parse, Scene};
use std::path::PathBuf;

fn path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../graphs/scenes")
        .join(format!("{name}.ron"))
}

fn text(name: &str) -> String {
    std::fs::read_to_string(path(name)).unwrap_or_else(|e| panic!("{e}"))
}

/// `name` with `casts_shadows: false` after the light's `intensity` line.
fn without_shadows(name: &str, intensity: &str) -> (String, Result<Scene, String>) {
    let src = text(name);
    let line = format!("intensity: {intensity},");
    assert!(src.contains(&line), "{name}: no `{line}`");
    let edited = src.replacen(&line, &format!("{line} casts_shadows: false,"), 1);
    let scene = parse(&path(name), &edited).map_err(|e| e.to_string());
    (edited, scene)
}

fn shadow_casters(scene: &Scene) -> f64 {
    graph_params(scene)["shadow_casters"]
}

#[test]
fn every_shipped_scene_says_whether_something_shadows_its_light() {
    for (name, casters) in [
        ("spot_colonnade", 1.0),
        ("sun_occluders", 1.0),
        ("point_room", 1.0),
        ("stained_glass", 1.0),
        ("unshadowed_point", 0.0),
        ("unshadowed_spot", 0.0),
        ("unshadowed_directional", 0.0),
        ("unshadowed_point_floor", 1.0),
        ("unshadowed_spot_floor", 1.0),
        ("unshadowed_directional_floor", 1.0),
    ] {
        let s = load(&path(name)).unwrap_or_else(|e| panic!("{e}"));
        assert!(s.light.casts_shadows, "{name}: the default");
        assert_eq!(shadow_casters(&s), casters, "{name}");
    }
}

#[test]
fn a_light_marked_as_casting_no_shadows_needs_no_shadow_map() {
    let (_, s) = without_shadows("spot_colonnade", "900.0");
    let s = s.unwrap_or_else(|e| panic!("{e}"));
    assert!(!s.light.casts_shadows);
    assert!(!s.primitives.is_empty());
    assert_eq!(shadow_casters(&s), 0.0);
}

#[test]
fn glass_under_a_light_that_casts_no_shadows_is_an_error_at_the_field() {
    let (edited, s) = without_shadows("stained_glass", "700.0");
    let err = s.expect_err("glass needs the shadow map's pass");
    let line = edited
        .lines()
        .position(|l| l.contains("casts_shadows: false"))
        .expect("edited line")
        + 1;
    assert!(
        err.contains(&format!("stained_glass.ron:{line}:"))
            && err.contains("light.casts_shadows")
            && err.contains("cannot shine through stained glass"),
        "{err}"
    );
}
