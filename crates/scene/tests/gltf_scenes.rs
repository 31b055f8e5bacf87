//! Scenes that bring a glTF file: meshes placed by the node tree, computed normals, materials,
//! the camera and the light in the scene's units, and scene values that win over the file's.

mod gltf_support;

use epigraph_scene::light::LightKind;
use glam::DVec3;
use gltf_support::{good, load_with, scene_text};

fn close(a: DVec3, b: DVec3) -> bool {
    (a - b).length() < 1e-6
}

#[test]
fn nodes_compose_transforms_and_normals_are_computed() {
    let (_, r) = load_with("compose", &good().to_string(), &scene_text(""));
    let s = r.unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.primitives.len(), 0);
    let set = &s.meshes;
    assert_eq!(set.meshes.len(), 1);
    assert_eq!(set.meshes[0].name, "tri");
    assert_eq!(set.meshes[0].indices, [0, 1, 2]);
    // Counter-clockwise in the XY plane: +Z everywhere.
    assert_eq!(set.meshes[0].normals, vec![[0.0, 0.0, 1.0]; 3]);
    assert_eq!(set.instances.len(), 1);
    let (lo, hi) = set.bounds().expect("one instance");
    assert!(
        close(lo, DVec3::new(0.0, 1.0, 0.0)) && close(hi, DVec3::new(2.0, 3.0, 0.0)),
        "{lo} {hi}"
    );
    assert_eq!(set.materials.len(), 1);
    assert_eq!(set.materials[0].base_color, [0.5, 0.25, 0.125]);
    assert_eq!(set.materials[0].emissive, [0.0, 0.0, 2.0]);
    // raster_meshes adds no primitives here.
    assert_eq!(s.raster_meshes(), s.meshes);
}

#[test]
fn camera_and_light_come_from_their_nodes_in_scene_units() {
    let (_, r) = load_with("units", &good().to_string(), &scene_text(""));
    let s = r.unwrap_or_else(|e| panic!("{e}"));
    assert!(close(s.camera.position, DVec3::new(0.0, 1.0, 10.0)));
    assert!(close(s.camera.forward(), DVec3::NEG_Z));
    assert!((s.camera.fov_y - 1.0).abs() < 1e-7);
    assert!((s.camera.near - 0.1).abs() < 1e-7);
    assert!((s.camera.far - 50.0).abs() < 1e-5, "{}", s.camera.far);
    // 3415 lux / 683 lm/W = 5 W/m^2, times the colour.
    assert!(
        close(s.light.radiance, DVec3::new(5.0, 4.5, 4.0)),
        "{}",
        s.light.radiance
    );
    let LightKind::Directional {
        direction,
        shadow_center,
        shadow_extent,
    } = s.light.kind
    else {
        panic!("directional")
    };
    assert!(close(direction, DVec3::NEG_Y), "{direction}");
    // The sphere around the bounds (0,1,0)-(2,3,0).
    assert!(
        close(shadow_center, DVec3::new(1.0, 2.0, 0.0)),
        "{shadow_center}"
    );
    assert!(
        (shadow_extent - 2f64.sqrt()).abs() < 1e-6,
        "{shadow_extent}"
    );
}

#[test]
fn point_and_spot_lights_map_candela_and_the_outer_cone() {
    let mut doc = good();
    doc["extensions"]["KHR_lights_punctual"]["lights"][0] = serde_json::json!({
        "type": "spot", "intensity": 683.0 * 12.0, "spot": { "outerConeAngle": 0.5, "innerConeAngle": 0.2 }
    });
    doc["nodes"][3]["translation"] = serde_json::json!([0.0, 8.0, 0.0]);
    let (_, r) = load_with("spot", &doc.to_string(), &scene_text(""));
    let s = r.unwrap_or_else(|e| panic!("{e}"));
    let LightKind::Spot {
        position,
        cone_half_angle,
        ..
    } = s.light.kind
    else {
        panic!("spot")
    };
    assert!(close(position, DVec3::new(0.0, 8.0, 0.0)));
    assert!((cone_half_angle - 0.5).abs() < 1e-7);
    assert!(close(s.light.kind.axis(), DVec3::NEG_Y));
    assert!(
        close(s.light.radiance, DVec3::splat(12.0)),
        "{}",
        s.light.radiance
    );
    doc["extensions"]["KHR_lights_punctual"]["lights"][0] =
        serde_json::json!({ "type": "point", "intensity": 683.0 * 3.0 });
    let (_, r) = load_with("point", &doc.to_string(), &scene_text(""));
    let s = r.unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.light.kind.code(), 0);
    assert!(close(s.light.radiance, DVec3::splat(3.0)));
}

#[test]
fn the_scene_files_camera_and_light_win() {
    let text = scene_text("").replace(
        "    medium:",
        "    camera: (position: (0.0, 2.0, 5.0), target: (0.0, 2.0, 0.0), fov_y_degrees: 45.0, near: 0.5, far: 20.0),\n    light: Point(position: (0.0, 6.0, 0.0), target: (0.0, 0.0, 0.0), intensity: 4.0),\n    medium:",
    );
    let (_, r) = load_with("wins", &good().to_string(), &text);
    let s = r.unwrap_or_else(|e| panic!("{e}"));
    assert!(close(s.camera.position, DVec3::new(0.0, 2.0, 5.0)));
    assert!((s.camera.fov_y - 45f64.to_radians()).abs() < 1e-12);
    assert_eq!(s.light.kind.position(), Some(DVec3::new(0.0, 6.0, 0.0)));
    assert_eq!(s.meshes.instances.len(), 1);
}

#[test]
fn unindexed_meshes_get_flat_normals() {
    // Two triangles sharing an edge, unindexed: each keeps its own face normal.
    let mut bytes = Vec::new();
    for v in [
        0.0f32, 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 0., 0., 1., 0., 0., 0., 1.,
    ] {
        bytes.extend_from_slice(&v.to_le_bytes());
    }
    let mut doc = good();
    doc["buffers"][0] =
        serde_json::json!({ "byteLength": 72, "uri": gltf_support::data_uri(&bytes) });
    doc["bufferViews"] = serde_json::json!([{ "buffer": 0, "byteLength": 72 }]);
    doc["accessors"] = serde_json::json!([{ "bufferView": 0, "componentType": 5126, "count": 6, "type": "VEC3", "min": [0,0,0], "max": [1,1,1] }]);
    doc["meshes"][0]["primitives"][0]
        .as_object_mut()
        .expect("primitive")
        .remove("indices");
    let (_, r) = load_with("flat", &doc.to_string(), &scene_text(""));
    let s = r.unwrap_or_else(|e| panic!("{e}"));
    let m = &s.meshes.meshes[0];
    assert_eq!(m.indices, [0, 1, 2, 3, 4, 5]);
    assert_eq!(&m.normals[..3], &[[0.0, 0.0, 1.0]; 3]);
    assert_eq!(&m.normals[3..], &[[1.0, 0.0, 0.0]; 3]);
}
