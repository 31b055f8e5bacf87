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

/// `good()` with a warm point lamp at (1, 4, 2) and a blue spot at (0, 6, 0) pointing down
/// added after its sun, placed in the order sun, lamp, spot.
fn three_lights() -> serde_json::Value {
    let mut doc = good();
    doc["extensions"]["KHR_lights_punctual"]["lights"]
        .as_array_mut()
        .expect("lights")
        .extend([
            serde_json::json!({ "name": "lamp", "type": "point", "intensity": 683.0 * 2.0, "color": [1.0, 0.5, 0.25] }),
            serde_json::json!({ "name": "spot", "type": "spot", "intensity": 683.0 * 8.0, "color": [0.5, 0.5, 1.0],
                                "spot": { "outerConeAngle": 0.4 } }),
        ]);
    let down = [
        -std::f64::consts::FRAC_1_SQRT_2,
        0.0,
        0.0,
        std::f64::consts::FRAC_1_SQRT_2,
    ];
    doc["nodes"].as_array_mut().expect("nodes").extend([
        serde_json::json!({ "translation": [1, 4, 2], "extensions": { "KHR_lights_punctual": { "light": 1 } } }),
        serde_json::json!({ "translation": [0, 6, 0], "rotation": down,
                            "extensions": { "KHR_lights_punctual": { "light": 2 } } }),
    ]);
    doc["scenes"][0]["nodes"] = serde_json::json!([0, 2, 3, 4, 5]);
    doc
}

#[test]
fn a_scene_without_lights_takes_every_gltf_light_in_placement_order() {
    let (_, r) = load_with("three", &three_lights().to_string(), &scene_text(""));
    let s = r.unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.light_count(), 3);
    let LightKind::Directional { direction, .. } = s.light.kind else {
        panic!("the sun first")
    };
    assert!(close(direction, DVec3::NEG_Y), "{direction}");
    assert!(close(s.light.radiance, DVec3::new(5.0, 4.5, 4.0)));
    let lamp = &s.more_lights[0];
    assert_eq!(lamp.kind.code(), 0);
    assert!(close(
        lamp.kind.position().expect("positional"),
        DVec3::new(1.0, 4.0, 2.0)
    ));
    assert!(
        close(lamp.radiance, DVec3::new(2.0, 1.0, 0.5)),
        "{}",
        lamp.radiance
    );
    let spot = &s.more_lights[1];
    let LightKind::Spot {
        position,
        cone_half_angle,
        ..
    } = spot.kind
    else {
        panic!("the spot last")
    };
    assert!(close(position, DVec3::new(0.0, 6.0, 0.0)), "{position}");
    assert!(
        close(spot.kind.axis(), DVec3::NEG_Y),
        "{}",
        spot.kind.axis()
    );
    assert!((cone_half_angle - 0.4).abs() < 1e-7);
    assert!(
        close(spot.radiance, DVec3::new(4.0, 4.0, 8.0)),
        "{}",
        spot.radiance
    );
    let used: Vec<&String> = s
        .notes
        .iter()
        .filter(|n| n.ends_with("of 3 used"))
        .collect();
    assert_eq!(used.len(), 3, "{:?}", s.notes);
    assert!(
        used[1].ends_with("glTF light 1 `lamp` of 3 used"),
        "{used:?}"
    );
}

#[test]
fn a_gltf_light_index_still_picks_that_light_alone() {
    let text = scene_text(", light: 2");
    let (_, r) = load_with("pick-one", &three_lights().to_string(), &text);
    let s = r.unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.light_count(), 1);
    assert_eq!(s.light.kind.code(), 1);
}

#[test]
fn more_gltf_lights_than_a_scene_holds_is_an_error_naming_the_file() {
    let mut doc = good();
    let lamp = serde_json::json!({ "type": "point", "intensity": 683.0 });
    doc["extensions"]["KHR_lights_punctual"]["lights"] = serde_json::json!(vec![lamp; 17]);
    let nodes: Vec<serde_json::Value> = (0..17)
        .map(|k| serde_json::json!({ "translation": [k, 5, 0], "extensions": { "KHR_lights_punctual": { "light": k } } }))
        .collect();
    doc["nodes"] = serde_json::json!([doc["nodes"][0], doc["nodes"][1], doc["nodes"][2]]);
    doc["nodes"].as_array_mut().expect("nodes").extend(nodes);
    doc["scenes"][0]["nodes"] = serde_json::json!((0..20).filter(|&n| n != 1).collect::<Vec<_>>());
    let (d, r) = load_with("seventeen", &doc.to_string(), &scene_text(""));
    let e = r.expect_err("17 lights").to_string();
    let e = e.replace(&format!("{}/", d.display()), "");
    assert!(
        e.starts_with("s.ron:2:11: gltf: the glTF file t.gltf places 17 lights, more than the 16 a scene may have"),
        "{e}"
    );
}
