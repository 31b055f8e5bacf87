//! Values the GPU cannot hold are errors at the value, with the range it can: f32 limits of
//! single values, depth ratios, and the brightest radiance a 16-bit target holds.

mod support;

use std::f64::consts::PI;
use support::{good_with, only_error, position_of, scene, SPOT, SUN};

/// 1-based line and column of `value` in `key: value` of `src` (the first such).
fn value_at(src: &str, key: &str, value: &str) -> (u32, u32) {
    let (line, column) = position_of(src, &format!("{key}: {value}"));
    (line, column + key.len() as u32 + 2)
}

/// The error of `GOOD` with `key: from` written `key: to`, which must be at the new value.
fn error_at_value(extra: &[(&str, &str)], key: &str, from: &str, to: &str) -> String {
    let mut changes = extra.to_vec();
    let (old, new) = (format!("{key}: {from}"), format!("{key}: {to}"));
    changes.push((&old, &new));
    let src = good_with(&changes);
    let (line, column, text) = only_error(&src);
    assert_eq!((line, column), value_at(&src, key, to), "{text}");
    text
}

/// The number after `at most ` / `at least ` in `text`.
fn bound(text: &str, which: &str) -> f64 {
    let rest = &text[text.find(which).unwrap_or_else(|| panic!("{text}")) + which.len()..];
    let end = rest.find([' ', ':', ')', ',']).unwrap_or(rest.len());
    rest[..end].parse().unwrap_or_else(|_| panic!("{text}"))
}

const VACUUM: [(&str, &str); 2] = [
    ("rayleigh: (0.01, 0.02, 0.04)", "rayleigh: (0.0, 0.0, 0.0)"),
    ("mie: 0.03", "mie: 0.0"),
];

#[test]
fn an_intensity_whose_radiance_overflows_16_bit_floats_names_the_largest() {
    let text = error_at_value(&[], "intensity", "10.0", "1e39");
    assert!(
        text.starts_with(
            "bad.ron:13:20: light.intensity: 1e39 is outside the range the GPU can hold (at most "
        ),
        "{text}"
    );
    assert!(text.contains("16-bit float"), "{text}");
    // Blue, the densest channel, beside the light: along a ray at h, ds / r^2 is dtheta / h,
    // so the most is e^(-beta h0) / h0 at the table's first row h0 = 30 / 512, times the
    // scattering integrated over theta in [0, pi]: 9 / 32 of beta_R and 0.750896 of beta_M
    // (Cornette-Shanks at g = 0.76, by a two-million-point quadrature). Plus the sphere's top
    // 3 m below the light: albedo e^(-3 beta) / (pi 9).
    let scattering = 0.04 * 9.0 / 32.0 + 0.03 * 0.750_896;
    let h0: f64 = 30.0 / 512.0;
    let per_watt = scattering * (-0.07 * h0).exp() / h0 + 0.5 * (-0.07f64 * 3.0).exp() / (9.0 * PI);
    let at_most = bound(&text, "at most ");
    assert!(
        at_most <= 65504.0 / per_watt && at_most > 0.99 * 65504.0 / per_watt,
        "{at_most} vs {}",
        65504.0 / per_watt
    );
    // The bound is true: the scene holds it and rejects a little more.
    scene(&good_with(&[(
        "intensity: 10.0",
        &format!("intensity: {at_most}"),
    )]));
    let more = format!("intensity: {}", at_most * 1.01);
    only_error(&good_with(&[("intensity: 10.0", &more)]));
}

#[test]
fn a_sun_too_bright_for_16_bit_floats_points_at_its_irradiance() {
    let text = error_at_value(&[(SPOT, SUN)], "irradiance", "5.0", "1e39");
    // Red, the clearest channel: albedo / pi plus the phase peak over (1 - e^(-0.04 30)) / 0.04.
    let g: f64 = 0.76;
    let peak = 3.0 * (1.0 + g) / (4.0 * PI * (2.0 + g * g) * (1.0 - g).powi(2));
    let scattering = 0.01 * 3.0 / (8.0 * PI) + 0.03 * peak;
    let per_unit = 0.5 / PI + scattering * (1.0 - (-1.2f64).exp()) / 0.04;
    let at_most = bound(&text, "at most ");
    assert!(
        at_most <= 65504.0 / per_unit && at_most > 0.99 * 65504.0 / per_unit,
        "{text}"
    );
}

#[test]
fn ambient_beyond_16_bit_floats_points_at_the_ambient() {
    let text = error_at_value(
        &[("shadow: (size: 256),", "shadow: (size: 256), ambient: 0.0,")],
        "ambient",
        "0.0",
        "1e39",
    );
    // The albedo is 0.5: ambient 131008 makes the largest 16-bit float.
    assert!(
        text.ends_with(
            "(at most 131000.0: albedo times ambient exceeds 65504.0, the largest 16-bit float)"
        ),
        "{text}"
    );
}

#[test]
fn intensity_times_colour_beyond_f32_is_an_error_where_nothing_scatters() {
    let black = [
        (
            "albedo: (0.5, 0.5, 0.5)),\n        Sphere",
            "albedo: (0.0, 0.0, 0.0)),\n        Sphere",
        ),
        (
            "radius: 1.0, albedo: (0.5, 0.5, 0.5)",
            "radius: 1.0, albedo: (0.0, 0.0, 0.0)",
        ),
    ];
    let extra: Vec<_> = VACUUM.iter().chain(&black).copied().collect();
    let text = error_at_value(&extra, "intensity", "10.0", "1e39");
    assert!(
        text.ends_with("(at most 3.4e38: times the colour it would exceed f32)"),
        "{text}"
    );
}

#[test]
fn coefficients_and_lengths_beyond_f32_products_are_errors_with_their_range() {
    let text = error_at_value(&[], "mie", "0.03", "1e39");
    assert!(
        text.ends_with(
            "medium.mie: 1e39 is outside the range the GPU can hold (at most 1e7 per m)"
        ),
        "{text}"
    );
    let text = error_at_value(&[(SPOT, SUN)], "shadow_extent", "20.0", "1e30");
    assert!(text.ends_with("light.shadow_extent: 1e30 is outside the range the GPU can hold (from 1e-15 to 1e15 m)"), "{text}");
    let text = error_at_value(&[], "radius", "1.0", "1e-20");
    assert!(
        text.contains("primitives[1].radius: 1e-20 is outside"),
        "{text}"
    );
    let text = error_at_value(&[], "far", "30.0", "1e30");
    assert!(text.contains("camera.far: 1e30 is outside"), "{text}");
    let text = error_at_value(&[], "offset", "0.0", "-2e15");
    assert!(text.contains("at most 1e15 m in magnitude"), "{text}");
    let text = error_at_value(&[], "position", "(0.0, 5.0, 0.0)", "(0.0, 1e20, 0.0)");
    assert!(text.ends_with("light.position: [0.0, 1e20, 0.0] is outside the range the GPU can hold (each component at most 1e15 m in magnitude)"), "{text}");
}

#[test]
fn angles_asymmetry_and_tiles_beyond_what_f32_resolves_are_errors() {
    let text = error_at_value(&[], "fov_y_degrees", "60.0", "1e-9");
    assert!(text.ends_with("(at least 0.001 degrees)"), "{text}");
    let text = error_at_value(&[], "g", "0.76", "0.995");
    assert!(text.contains("must be in [-0.99, 0.99]"), "{text}");
    // 0.99 itself is accepted, and so is a light with the narrowest cone.
    scene(&good_with(&[("g: 0.76", "g: -0.99")]));
    scene(&good_with(&[(
        "cone_half_angle_degrees: 30.0",
        "cone_half_angle_degrees: 0.001",
    )]));
    let glass = "shadow: (size: 256),\n    glass: (center: (0.0, 3.0, 0.0), normal: (0.0, 1.0, 0.0), half_size: (1.0, 1.0), tiles: (2, 2), colors: [(1.0, 0.0, 0.0)]),";
    let text = error_at_value(
        &[("shadow: (size: 256),", glass)],
        "tiles",
        "(2, 2)",
        "(100000, 2)",
    );
    assert!(
        text.ends_with("glass.tiles: [100000, 2]: tile counts must be in [1, 65536]"),
        "{text}"
    );
}

#[test]
fn a_near_plane_f32_depth_cannot_resolve_names_the_smallest_near() {
    let text = error_at_value(&[], "near", "0.1", "1e-7");
    assert!(
        text.starts_with("bad.ron:6:15: camera.near: 1e-7 is too small for far 30.0"),
        "{text}"
    );
    // 30 / 65536 = 0.000457763..., rounded up.
    assert_eq!(bound(&text, "at least "), 0.000458, "{text}");
    scene(&good_with(&[("near: 0.1", "near: 0.000458")]));
}

#[test]
fn a_far_plane_beyond_the_depth_ratio_in_a_clear_medium_is_an_error_at_near() {
    // Without extinction nothing clamps the tracing distance: 1e5 / 0.1 exceeds 65536.
    let mut changes = VACUUM.to_vec();
    changes.push(("far: 30.0", "far: 100000.0"));
    let src = good_with(&changes);
    let (line, column, text) = only_error(&src);
    assert_eq!((line, column), value_at(&src, "near", "0.1"), "{text}");
    assert_eq!(bound(&text, "at least "), 1.53, "{text}");
    assert_eq!(bound(&text, "far at most "), 6550.0, "{text}");
}

#[test]
fn a_light_touching_a_surface_is_an_error_at_its_position() {
    // A micrometre above the sphere's top: the shadow map (38.1 m deep) cannot start nearer
    // than 38.1 / 65536 m along its axis, 0.00075 m at the frustum's corners.
    let text = error_at_value(&[], "position", "(0.0, 5.0, 0.0)", "(0.0, 2.000001, 0.0)");
    assert!(
        text.contains("the light is 1e-6 m from primitives[1]"),
        "{text}"
    );
    assert_eq!(bound(&text, "at least "), 0.00075, "{text}");
    // That close, a dim light keeps the sphere's radiance within 16-bit floats.
    scene(&good_with(&[
        ("position: (0.0, 5.0, 0.0)", "position: (0.0, 2.00075, 0.0)"),
        ("intensity: 10.0", "intensity: 0.001"),
    ]));
}

#[test]
fn a_zero_direction_is_an_error_at_the_vector() {
    let text = error_at_value(&[], "normal", "(0.0, 1.0, 0.0)", "(0.0, 0.0, 0.0)");
    assert!(
        text.ends_with("primitives[0].normal: [0.0, 0.0, 0.0] is not a direction (zero length)"),
        "{text}"
    );
    let text = error_at_value(
        &[(SPOT, SUN)],
        "direction",
        "(0.3, -1.0, 0.2)",
        "(0.0, 0.0, -0.0)",
    );
    assert!(text.contains("light.direction:"), "{text}");
}
