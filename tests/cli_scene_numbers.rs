//! Scene numbers the GPU cannot hold, met where a user meets them: `epigraph render` of the
//! default scene with one value changed. Values beyond f32 or 16-bit float range, and a near
//! plane f32 depth cannot resolve, exit 1 at the value's line and column with nothing written
//! and the scene file unchanged; vectors of extreme but finite length render exactly as their
//! unit vectors do, and a far plane beyond the medium's reach renders a finite, lit image.
//!
//! What each test checks:
//! - `values_beyond_what_the_gpu_holds_are_errors_at_the_value`: intensity, mie and ambient
//!   of 1e39, the sun's shadow_extent of 1e30 and near 1e-7, each message and position
//! - `a_plane_normal_of_length_1e200_is_the_unit_normal`: the PNG is byte-identical
//! - `a_sun_direction_of_length_1e155_is_the_unit_direction`: the PNG is byte-identical
//! - `a_far_plane_far_beyond_the_medium_renders_lit`: exit 0, mean brightness within a factor
//!   of two of far 60

mod cli_support;

use cli_support::{epigraph, scratch, text};
use std::path::{Path, PathBuf};

const COLONNADE: &str = "graphs/scenes/spot_colonnade.ron";
const SUN: &str = "graphs/scenes/unshadowed_directional.ron";

/// `scene` with the first `from` replaced by `to`, written to a scratch file; the file and
/// the 1-based line and column where `to`'s value starts (after its `key: `, if any).
fn edited(test: &str, scene: &str, from: &str, to: &str) -> (PathBuf, String, u32, u32) {
    let source = std::fs::read_to_string(scene).unwrap();
    let at = source
        .find(from)
        .unwrap_or_else(|| panic!("`{from}` not in {scene}"));
    let edited = source.replacen(from, to, 1);
    let value = at + to.find(": ").map_or(0, |i| i + 2);
    let line = edited[..value].matches('\n').count() as u32 + 1;
    let column = (value - edited[..value].rfind('\n').map_or(0, |i| i + 1)) as u32 + 1;
    let path = scratch(test).join("scene.ron");
    std::fs::write(&path, &edited).unwrap();
    (path, edited, line, column)
}

/// Renders `scene` at 16x9 with the lavapipe profile to `png`.
fn render(scene: &Path, png: &Path) -> std::process::Output {
    epigraph(&[
        "render",
        "--scene",
        scene.to_str().unwrap(),
        "--size",
        "16x9",
        "--profile",
        "lavapipe",
        "--out",
        png.to_str().unwrap(),
    ])
}

#[test]
fn values_beyond_what_the_gpu_holds_are_errors_at_the_value() {
    let cases = [
        (
            COLONNADE,
            "intensity: 900.0",
            "intensity: 1e39",
            "light.intensity: 1e39 is outside the range the GPU can hold",
        ),
        (
            COLONNADE,
            "mie: 0.025",
            "mie: 1e39",
            "medium.mie: 1e39 is outside the range the GPU can hold (at most 1e7 per m)",
        ),
        (
            COLONNADE,
            "ambient: 0.02",
            "ambient: 1e39",
            "ambient: 1e39 is outside the range the GPU can hold",
        ),
        (
            COLONNADE,
            "near: 0.1",
            "near: 1e-7",
            "camera.near: 1e-7 is too small for far 60.0",
        ),
        (
            SUN,
            "shadow_extent: 40.0",
            "shadow_extent: 1e30",
            "light.shadow_extent: 1e30 is outside the range the GPU can hold",
        ),
    ];
    for (i, (scene, from, to, message)) in cases.iter().enumerate() {
        let (path, source, line, column) = edited(&format!("scene_numbers_{i}"), scene, from, to);
        let png = path.with_extension("png");
        let out = render(&path, &png);
        let stderr = text(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{to}: {stderr}");
        let expected = format!("{}:{line}:{column}: {message}", path.display());
        assert!(
            stderr.starts_with(&expected),
            "{to}:\n{stderr}\nexpected {expected}"
        );
        assert!(!png.exists(), "{to} wrote an image");
        assert_eq!(std::fs::read_to_string(&path).unwrap(), source);
    }
}

/// The PNG of `scene` and of `scene` with `from` replaced by `to`.
fn both_renders(test: &str, scene: &str, from: &str, to: &str) -> (Vec<u8>, Vec<u8>) {
    let (path, _, _, _) = edited(test, scene, from, to);
    let (a, b) = (path.with_extension("a.png"), path.with_extension("b.png"));
    for (s, png) in [(Path::new(scene), &a), (path.as_path(), &b)] {
        let out = render(s, png);
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    }
    (std::fs::read(a).unwrap(), std::fs::read(b).unwrap())
}

#[test]
fn a_plane_normal_of_length_1e200_is_the_unit_normal() {
    let (unit, huge) = both_renders(
        "scene_numbers_normal",
        COLONNADE,
        "normal: (0.0, 1.0, 0.0)",
        "normal: (0.0, 1e200, 0.0)",
    );
    assert!(unit == huge, "the floor changed with its normal's length");
}

#[test]
fn a_sun_direction_of_length_1e155_is_the_unit_direction() {
    let (unit, huge) = both_renders(
        "scene_numbers_direction",
        SUN,
        "direction: (0.3, -0.6, -1.0)",
        "direction: (0.3e155, -0.6e155, -1.0e155)",
    );
    assert!(
        unit == huge,
        "the light changed with its direction's length"
    );
}

fn mean(png: &[u8]) -> f64 {
    let img = image::load_from_memory(png).unwrap().to_rgb8();
    let sum: u64 = img.pixels().flat_map(|p| p.0).map(u64::from).sum();
    sum as f64 / (img.width() * img.height() * 3) as f64
}

#[test]
fn a_far_plane_far_beyond_the_medium_renders_lit() {
    let (near_far, far_far) =
        both_renders("scene_numbers_far", COLONNADE, "far: 60.0", "far: 40000.0");
    let (a, b) = (mean(&near_far), mean(&far_far));
    assert!(a > 1.0, "far 60 is black ({a})");
    assert!(
        b > a / 2.0 && b < a * 2.0,
        "far 40000: mean {b} against {a} at far 60"
    );
}
