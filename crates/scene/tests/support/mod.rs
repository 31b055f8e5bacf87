//! A valid scene text to change one value of, and the error a changed text gives.
// Each test crate uses part of it.
#![allow(dead_code)]

use epigraph_scene::{parse, Scene};
use std::path::Path;

/// A spot light over a plane and a sphere.
pub const GOOD: &str = r#"(
    camera: (
        position: (0.0, 1.0, 8.0),
        target: (0.0, 2.0, 0.0),
        fov_y_degrees: 60.0,
        near: 0.1,
        far: 30.0,
    ),
    light: Spot(
        position: (0.0, 5.0, 0.0),
        target: (0.0, 0.0, 0.0),
        cone_half_angle_degrees: 30.0,
        intensity: 10.0,
    ),
    medium: (
        rayleigh: (0.01, 0.02, 0.04),
        mie: 0.03,
        mie_phase: CornetteShanks(g: 0.76),
    ),
    shadow: (size: 256),
    primitives: [
        Plane(normal: (0.0, 1.0, 0.0), offset: 0.0, albedo: (0.5, 0.5, 0.5)),
        Sphere(center: (0.0, 1.0, 0.0), radius: 1.0, albedo: (0.5, 0.5, 0.5)),
    ],
)
"#;

/// The spot light of [`GOOD`], as written.
pub const SPOT: &str = "Spot(
        position: (0.0, 5.0, 0.0),
        target: (0.0, 0.0, 0.0),
        cone_half_angle_degrees: 30.0,
        intensity: 10.0,
    )";

/// A sun to put in its place.
pub const SUN: &str = "Directional(
        direction: (0.3, -1.0, 0.2),
        irradiance: 5.0,
        shadow_center: (0.0, 1.0, 0.0),
        shadow_extent: 20.0,
    )";

/// [`GOOD`] with every `(from, to)` replacement made; each `from` must occur.
pub fn good_with(changes: &[(&str, &str)]) -> String {
    changes.iter().fold(GOOD.to_owned(), |text, (from, to)| {
        assert!(text.contains(from), "no `{from}` in the scene text");
        text.replacen(from, to, 1)
    })
}

/// The scene `src` describes; panics with the errors if it does not load.
pub fn scene(src: &str) -> Scene {
    parse(Path::new("good.ron"), src).unwrap_or_else(|e| panic!("{e}"))
}

/// The one error of `src` as `(line, column, message)`.
pub fn only_error(src: &str) -> (u32, u32, String) {
    let errors = parse(Path::new("bad.ron"), src)
        .expect_err("the scene must be rejected")
        .0;
    assert_eq!(errors.len(), 1, "{errors:?}");
    let e = &errors[0];
    assert_eq!(e.location.file, Path::new("bad.ron"));
    (e.location.line, e.location.column, e.to_string())
}

/// [`GOOD`] with its `light` replaced by a `lights` list of `lights`, one a line.
pub fn with_lights(lights: &[&str]) -> String {
    let list: String = lights.iter().map(|l| format!("        {l},\n")).collect();
    good_with(&[(
        &format!("light: {SPOT},\n"),
        &format!("lights: [\n{list}    ],\n"),
    )])
}

/// 1-based line and column where `needle` first starts in `src`.
pub fn position_of(src: &str, needle: &str) -> (u32, u32) {
    let start = src.find(needle).unwrap_or_else(|| panic!("no `{needle}`"));
    let before = &src[..start];
    let line = before.matches('\n').count() + 1;
    let column = start - before.rfind('\n').map_or(0, |i| i + 1) + 1;
    (line as u32, column as u32)
}
