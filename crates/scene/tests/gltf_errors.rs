//! Bad glTF files and references: each is one positioned error naming what is wrong, never a
//! panic. Problems inside the file are at `t.gltf:1:1` (JSON syntax at its line and column),
//! problems with the reference at the scene file's `gltf` field.

mod gltf_support;

use gltf_support::{error_of, good, load_with, scene_text};
use serde_json::json;

#[test]
fn a_missing_file_is_reported_at_the_reference() {
    let d = gltf_support::dir("missing");
    std::fs::write(d.join("s.ron"), scene_text("")).expect("write scene");
    let e = epigraph_scene::load(&d.join("s.ron")).expect_err("no glTF file");
    let text = e.to_string().replace(&format!("{}/", d.display()), "");
    // Line 2 holds `gltf: (path: ...)`, the path's value at column 18.
    assert!(
        text.starts_with("s.ron:2:18: gltf.path: glTF file "),
        "{text}"
    );
    assert!(text.contains("t.gltf"), "{text}");
}

#[test]
fn malformed_json_is_reported_at_its_line_and_column() {
    let (d, r) = load_with(
        "json",
        "{\n  \"asset\": {\n    \"version\": \"2.0\",,\n",
        &scene_text(""),
    );
    let text = r
        .expect_err("bad JSON")
        .to_string()
        .replace(&format!("{}/", d.display()), "");
    assert!(text.starts_with("t.gltf:3:22: glTF JSON: "), "{text}");
}

#[test]
fn an_accessor_longer_than_its_view_names_mesh_primitive_and_accessor() {
    let mut doc = good();
    doc["accessors"][0]["count"] = json!(4);
    assert_eq!(
        error_of("short-view", &doc),
        "t.gltf:1:1: mesh `tri` (index 0), primitive 0: accessor 0: needs 48 bytes of buffer view 0, which holds 36"
    );
}

#[test]
fn a_buffer_shorter_than_its_byte_length_is_reported() {
    let mut doc = good();
    doc["buffers"][0]["byteLength"] = json!(64);
    doc["bufferViews"][1]["byteLength"] = json!(28);
    assert_eq!(
        error_of("short-buffer", &doc),
        "t.gltf:1:1: buffer 0: holds 42 bytes, less than its byteLength 64"
    );
}

#[test]
fn a_view_past_the_buffer_is_reported() {
    let mut doc = good();
    doc["buffers"][0]["byteLength"] = json!(42);
    doc["bufferViews"][1]["byteOffset"] = json!(40);
    let e = error_of("view-past", &doc);
    assert!(
        e.contains("mesh `tri` (index 0), primitive 0: accessor 1: buffer view 1 ends at byte 46, past the 42 bytes of buffer 0")
            || e.contains("bufferViews[1]"),
        "{e}"
    );
}

#[test]
fn only_triangles_are_supported() {
    let mut doc = good();
    doc["meshes"][0]["primitives"][0]["mode"] = json!(1);
    assert_eq!(
        error_of("mode", &doc),
        "t.gltf:1:1: mesh `tri` (index 0), primitive 0: mode Lines is not supported (only TRIANGLES)"
    );
}

#[test]
fn an_index_past_the_vertices_is_reported() {
    let mut bytes = gltf_support::triangle_bytes();
    bytes[40] = 7;
    let mut doc = good();
    doc["buffers"][0]["uri"] = json!(gltf_support::data_uri(&bytes));
    assert_eq!(
        error_of("index", &doc),
        "t.gltf:1:1: mesh `tri` (index 0), primitive 0: index 2 is 7, out of range for 3 vertices"
    );
}

#[test]
fn a_reference_past_an_array_is_a_validation_error() {
    let mut doc = good();
    doc["nodes"][1]["mesh"] = json!(5);
    let e = error_of("ref", &doc);
    assert!(e.starts_with("t.gltf:1:1: nodes[1].mesh: "), "{e}");
}

#[test]
fn non_finite_and_out_of_range_numbers_are_reported() {
    let mut bytes = gltf_support::triangle_bytes();
    bytes[12..16].copy_from_slice(&f32::NAN.to_le_bytes());
    let mut doc = good();
    doc["buffers"][0]["uri"] = json!(gltf_support::data_uri(&bytes));
    let e = error_of("nan", &doc);
    assert!(
        e.starts_with("t.gltf:1:1: mesh `tri` (index 0), primitive 0: accessor 0: element 1 [NaN, 0.0, 0.0] is not finite"),
        "{e}"
    );
    let mut doc = good();
    doc["nodes"][0]["translation"] = json!([2e15, 0, 0]);
    let e = error_of("far-node", &doc);
    assert!(
        e.starts_with("t.gltf:1:1: node `parent` (index 0): it lies at "),
        "{e}"
    );
    let mut doc = good();
    doc["cameras"][0]["perspective"]["yfov"] = json!(3.2);
    let e = error_of("fov", &doc);
    assert!(e.starts_with("t.gltf:1:1: camera 0: yfov 3.2 rad"), "{e}");
    let mut doc = good();
    doc["extensions"]["KHR_lights_punctual"]["lights"][0]["intensity"] = json!(-1.0);
    let e = error_of("intensity", &doc);
    assert_eq!(
        e,
        "t.gltf:1:1: light `sun` (index 0): intensity -1 must be a finite number >= 0"
    );
    let mut doc = good();
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = json!([1.5, 0, 0, 1]);
    let e = error_of("albedo", &doc);
    assert!(
        e.starts_with("t.gltf:1:1: material 0: baseColorFactor [1.5, 0.0, 0.0, 1.0]"),
        "{e}"
    );
}

#[test]
fn a_scene_needing_a_camera_or_light_the_file_lacks_is_reported_at_the_reference() {
    let mut doc = good();
    doc["nodes"][2]
        .as_object_mut()
        .expect("node")
        .remove("camera");
    let e = error_of("no-camera", &doc);
    assert!(
        e.starts_with(
            "s.ron:2:11: gltf: the scene gives no `camera` and the glTF file places none"
        ),
        "{e}"
    );
    let mut doc = good();
    doc["nodes"][3]
        .as_object_mut()
        .expect("node")
        .remove("extensions");
    let e = error_of("no-light", &doc);
    assert!(
        e.starts_with("s.ron:2:11: gltf: the scene gives no `light`"),
        "{e}"
    );
    let (d, r) = load_with(
        "camera-index",
        &good().to_string(),
        &scene_text(", camera: 3"),
    );
    let e = r
        .expect_err("no camera 3")
        .to_string()
        .replace(&format!("{}/", d.display()), "");
    assert!(e.starts_with("s.ron:2:"), "{e}");
    assert!(
        e.contains("gltf.camera: camera 3 is out of range: the glTF file has 1"),
        "{e}"
    );
}

#[test]
fn a_scene_with_neither_gltf_nor_camera_is_an_error() {
    let text = "(\n    light: Point(position: (0.0, 6.0, 0.0), target: (0.0, 0.0, 0.0), intensity: 4.0),\n    medium: (),\n    shadow: (size: 512),\n)\n";
    let e = epigraph_scene::parse(std::path::Path::new("s.ron"), text).expect_err("no camera");
    assert_eq!(e.list().len(), 1, "{e}");
    assert!(
        e.to_string()
            .starts_with("s.ron:1:1: camera: the scene has no camera"),
        "{e}"
    );
}

#[test]
fn a_node_scaling_its_mesh_past_the_gpu_range_is_reported() {
    let mut doc = good();
    doc["nodes"][1]["scale"] = json!([1e16, 1, 1]);
    assert_eq!(
        error_of("scaled", &doc),
        "t.gltf:1:1: node `child` (index 1): it places mesh 0 outside the range the GPU can hold (each coordinate at most 1e15 m in magnitude)"
    );
}

#[test]
fn a_node_tree_with_a_cycle_is_an_error_not_a_hang() {
    let mut doc = good();
    doc["nodes"][1]["children"] = json!([0]);
    let e = error_of("cycle", &doc);
    assert!(e.starts_with("t.gltf:1:1: "), "{e}");
    assert!(
        e.contains("node `parent` (index 0): is its own ancestor") || e.contains("nodes"),
        "{e}"
    );
}
