//! `FrameDriver::set_view` fits the light's shadow range to the moved view as loading fits it,
//! and refuses a view no range fits, keeping the previous one (64 x 36, lavapipe profile).

use epigraph_frame::{open_gpu, FrameDriver, FrameError, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_scene::light::LightKind;
use epigraph_scene::Scene;
use glam::DVec3;
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn shipped() -> Scene {
    epigraph_scene::load(&root().join("graphs/scenes/spot_colonnade.ron"))
        .unwrap_or_else(|e| panic!("{e}"))
}

/// The colonnade with `from` replaced by `to` in its file.
fn colonnade(from: &str, to: &str) -> Scene {
    let path = root().join("graphs/scenes/spot_colonnade.ron");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    assert!(text.contains(from), "no `{from}` in the colonnade");
    epigraph_scene::parse(&path, &text.replacen(from, to, 1)).unwrap_or_else(|e| panic!("{e}"))
}

fn driver(scene: &Scene) -> FrameDriver {
    let gpu = open_gpu(wgpu::Features::FLOAT32_FILTERABLE | wgpu::Features::FLOAT32_BLENDABLE)
        .unwrap_or_else(|e| panic!("no GPU adapter for the frame test: {e}"));
    let mut spec = FrameSpec::new(&root(), Variant::by_name("epipolar").unwrap());
    spec.params = ParamSet::profile(&root().join("graphs/profiles.ron"), "lavapipe")
        .unwrap_or_else(|e| panic!("{e}"))
        .with("screen.w", 64.0)
        .with("screen.h", 36.0);
    FrameDriver::new(&gpu, scene, &spec).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn a_moved_camera_gets_the_shadow_range_of_the_moved_scene_file() {
    let shipped = shipped();
    let moved = colonnade("position: (0.0, 2.0, 14.0),", "position: (0.0, 2.0, 40.0),");
    let mut d = driver(&shipped);
    d.set_view(&moved.camera, &shipped.light)
        .unwrap_or_else(|e| panic!("{e}"));
    let fitted = d.scene().light;
    assert_eq!(
        (fitted.near, fitted.far),
        (moved.light.near, moved.light.far)
    );
    assert!(fitted.far > shipped.light.far + 25.0, "{} m", fitted.far);
}

#[test]
fn a_light_moved_against_a_surface_is_refused_and_the_frame_keeps_its_view() {
    let shipped = shipped();
    let mut d = driver(&shipped);
    d.run_frame().unwrap_or_else(|e| panic!("{e}"));
    let before = d.radiance().unwrap_or_else(|e| panic!("{e}"));
    let mut light = shipped.light;
    // 0.1 mm above the lintel's top face (y = 6.5).
    if let LightKind::Spot { position, .. } = &mut light.kind {
        *position = DVec3::new(0.0, 6.5001, 0.0);
    }
    let err = d.set_view(&shipped.camera, &light).unwrap_err();
    assert!(matches!(err, FrameError::View(_)), "{err:?}");
    let text = err.to_string();
    assert!(text.starts_with("the moved view: the light is"), "{text}");
    assert!(text.contains("m from primitives["), "{text}");
    assert_eq!(d.scene().light, shipped.light);
    d.run_frame().unwrap_or_else(|e| panic!("{e}"));
    let after = d.radiance().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        before.data, after.data,
        "the refused view reached the frame"
    );
}
