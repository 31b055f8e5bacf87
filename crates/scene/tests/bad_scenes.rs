//! Bad scene files are error values with file:line:column, never panics.

mod support;

use epigraph_scene::parse;
use std::path::Path;
use support::{only_error, GOOD};

#[test]
fn the_reference_text_is_valid() {
    let scene = parse(Path::new("good.ron"), GOOD).expect("valid scene");
    assert_eq!(scene.primitives.len(), 2);
    assert_eq!(scene.shadow_size, 256);
}

#[test]
fn unknown_primitive_points_at_the_variant() {
    let src = GOOD.replace("Sphere(center", "Torus(center");
    let (line, column, text) = only_error(&src);
    assert_eq!((line, column), (23, 9), "{text}");
    assert!(text.contains("Torus"), "{text}");
    assert!(text.starts_with("bad.ron:23:9: "), "{text}");
}

#[test]
fn negative_coefficient_points_at_the_value() {
    let src = GOOD.replace("mie: 0.03", "mie: -0.03");
    let (line, column, text) = only_error(&src);
    assert_eq!((line, column), (17, 14), "{text}");
    assert!(
        text.contains("medium.mie") && text.contains("-0.03"),
        "{text}"
    );
    let src = GOOD.replace("(0.01, 0.02, 0.04)", "(0.01, -0.02, 0.04)");
    let (line, column, text) = only_error(&src);
    assert_eq!((line, column), (16, 19), "{text}");
    assert!(text.contains("medium.rayleigh"), "{text}");
}

#[test]
fn camera_looking_along_up_points_at_the_target() {
    let src = GOOD.replace("target: (0.0, 2.0, 0.0)", "target: (0.0, 9.0, 8.0)");
    let (line, column, text) = only_error(&src);
    assert_eq!((line, column), (4, 17), "{text}");
    assert!(text.contains("up vector"), "{text}");
    let src = GOOD.replace("near: 0.1,", "near: 0.1, up: (0.0, 0.0, -2.0),");
    let src = src.replace("target: (0.0, 2.0, 0.0)", "target: (0.0, 1.0, 0.0)");
    let (line, column, text) = only_error(&src);
    assert_eq!((line, column), (4, 17), "{text}");
}

#[test]
fn zero_size_shadow_map_points_at_the_size() {
    let src = GOOD.replace("size: 256", "size: 0");
    let (line, column, text) = only_error(&src);
    assert_eq!((line, column), (20, 20), "{text}");
    assert!(
        text.contains("shadow.size") && text.contains("[1, 16384]"),
        "{text}"
    );
}

#[test]
fn every_problem_is_reported_in_one_pass() {
    let src = GOOD
        .replace("size: 256", "size: 0")
        .replace("radius: 1.0", "radius: 0.0")
        .replace("g: 0.76", "g: 1.5")
        .replace(
            "cone_half_angle_degrees: 30.0",
            "cone_half_angle_degrees: 95.0",
        );
    let errors = parse(Path::new("bad.ron"), &src).expect_err("rejected").0;
    let at: Vec<(u32, u32)> = errors
        .iter()
        .map(|e| (e.location.line, e.location.column))
        .collect();
    assert_eq!(
        at,
        vec![(12, 34), (18, 38), (20, 20), (23, 49)],
        "{errors:?}"
    );
    assert!(
        errors[3].message.starts_with("primitives[1].radius:"),
        "{}",
        errors[3]
    );
}

#[test]
fn syntax_error_has_its_position() {
    let src = GOOD.replace("far: 30.0,", "far: 30.0 near: 1.0,");
    let (line, _, text) = only_error(&src);
    assert_eq!(line, 7, "{text}");
}

#[test]
fn missing_file_is_an_error_value() {
    let errors = epigraph_scene::load(Path::new("/nonexistent/scene.ron"))
        .expect_err("missing")
        .0;
    assert!(
        errors[0].message.starts_with("cannot read the file"),
        "{}",
        errors[0]
    );
}
