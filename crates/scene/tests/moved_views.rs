//! A moved camera or light gets the shadow range loading would give the moved scene
//! (`ranges::refit_shadow_range`), and the point-light table's range follows the light's
//! distance, so a light beyond the far plane loads and stays covered.

use epigraph_scene::light::LightKind;
use epigraph_scene::ranges::refit_shadow_range;
use epigraph_scene::{load, parse, Scene};
use glam::DVec3;
use std::path::{Path, PathBuf};

fn file(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../graphs/scenes/{name}.ron"))
}

/// Scene `name` with `from` replaced by `to` in its file.
fn edited(name: &str, from: &str, to: &str) -> Scene {
    let path = file(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    assert!(text.contains(from), "{}: no `{from}`", path.display());
    parse(&path, &text.replacen(from, to, 1)).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn a_moved_camera_gets_the_shadow_range_loading_gives() {
    let mut moved = load(&file("spot_colonnade")).unwrap_or_else(|e| panic!("{e}"));
    let before = moved.light;
    moved.camera.position = DVec3::new(0.0, 2.0, 40.0);
    refit_shadow_range(&mut moved).unwrap_or_else(|e| panic!("{e}"));
    let loaded = edited(
        "spot_colonnade",
        "position: (0.0, 2.0, 14.0),",
        "position: (0.0, 2.0, 40.0),",
    );
    assert_eq!(
        (moved.light.near, moved.light.far),
        (loaded.light.near, loaded.light.far)
    );
    // The range now reaches the farthest traced point from the farther eye: 26 m more.
    let grew = moved.light.far - before.far;
    let expected = (DVec3::new(0.0, 9.0, -9.0) - DVec3::new(0.0, 2.0, 40.0)).length()
        - (DVec3::new(0.0, 9.0, -9.0) - DVec3::new(0.0, 2.0, 14.0)).length();
    assert!((grew - expected).abs() < 1e-9, "{grew} against {expected}");
}

#[test]
fn a_light_moved_against_a_surface_is_refused_and_the_scene_kept() {
    let mut scene = load(&file("spot_colonnade")).unwrap_or_else(|e| panic!("{e}"));
    let kept = scene.clone();
    // The lintel's top face is at y = 6.5; a light 0.1 mm above it needs a nearer plane than
    // f32 depth resolves against a far plane of about 84 m.
    if let LightKind::Spot { position, .. } = &mut scene.light.kind {
        *position = DVec3::new(0.0, 6.5001, 0.0);
    }
    let light = scene.light;
    let err = refit_shadow_range(&mut scene).unwrap_err();
    assert!(err.contains("m from primitives["), "{err}");
    assert!(err.contains("needs every surface at least"), "{err}");
    assert_eq!(
        (scene.light.near, scene.light.far),
        (kept.light.near, kept.light.far)
    );
    assert_eq!(scene.light.kind, light.kind);
}

#[test]
fn the_table_covers_a_light_beyond_the_far_plane() {
    let near = load(&file("unshadowed_point")).unwrap_or_else(|e| panic!("{e}"));
    // Within the far plane (8.1 m of 30): twice the tracing distance, as before.
    assert_eq!(near.table_range(), 2.0 * near.camera.far);
    // The camera 40 m from the light, 10 m beyond its 30 m far plane: the file loads, and the
    // table reaches the far end of a ray that starts 40 m before the light's closest approach.
    let far = edited(
        "unshadowed_point",
        "position: (0.0, 1.0, 8.0),",
        "position: (0.0, 1.0, 40.0),",
    );
    let d = (DVec3::new(1.0, 2.5, 0.0) - far.camera.position).length();
    assert!(d > far.camera.far, "{d}");
    assert_eq!(far.table_range(), far.camera.far + d);
}
