//! A small valid glTF file to change one value of, written with a scene referencing it into
//! a fresh temporary directory.
// Each test crate uses part of it.
#![allow(dead_code)]

use epigraph_scene::{load, Scene};
use epigraph_source::Errors;
use serde_json::Value;
use std::path::PathBuf;

/// The triangle (0,0,0), (1,0,0), (0,1,0) as f32 positions, then u16 indices 0, 1, 2.
pub fn triangle_bytes() -> Vec<u8> {
    let mut bytes = Vec::new();
    for v in [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
        bytes.extend_from_slice(&v.to_le_bytes());
    }
    for i in [0u16, 1, 2] {
        bytes.extend_from_slice(&i.to_le_bytes());
    }
    bytes
}

/// A data URI of `bytes`.
pub fn data_uri(bytes: &[u8]) -> String {
    format!(
        "data:application/octet-stream;base64,{}",
        epigraph_scene::base64::encode(bytes)
    )
}

/// One triangle mesh under a translated parent (child scaled by 2), a camera at (0, 1, 10)
/// looking down -Z, and a directional light of 3415 lux shining straight down.
pub fn good() -> Value {
    let text = r#"{
  "asset": { "version": "2.0" },
  "scene": 0,
  "scenes": [{ "nodes": [0, 2, 3] }],
  "nodes": [
    { "name": "parent", "translation": [0, 1, 0], "children": [1] },
    { "name": "child", "mesh": 0, "scale": [2, 2, 2] },
    { "name": "eye", "camera": 0, "translation": [0, 1, 10] },
    { "name": "sun", "rotation": [-0.70710678, 0, 0, 0.70710678],
      "extensions": { "KHR_lights_punctual": { "light": 0 } } }
  ],
  "cameras": [{ "type": "perspective", "perspective": { "yfov": 1.0, "znear": 0.1, "zfar": 50 } }],
  "extensionsUsed": ["KHR_lights_punctual"],
  "extensions": { "KHR_lights_punctual": { "lights": [
    { "name": "sun", "type": "directional", "intensity": 3415, "color": [1, 0.9, 0.8] }
  ] } },
  "materials": [{ "pbrMetallicRoughness": { "baseColorFactor": [0.5, 0.25, 0.125, 1] },
                  "emissiveFactor": [0, 0, 2] }],
  "meshes": [{ "name": "tri", "primitives": [{ "attributes": { "POSITION": 0 }, "indices": 1, "material": 0 }] }],
  "accessors": [
    { "bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0] },
    { "bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR" }
  ],
  "bufferViews": [
    { "buffer": 0, "byteOffset": 0, "byteLength": 36 },
    { "buffer": 0, "byteOffset": 36, "byteLength": 6 }
  ],
  "buffers": [{ "byteLength": 42, "uri": "" }]
}"#;
    let mut doc: Value = serde_json::from_str(text).expect("the base glTF is JSON");
    doc["buffers"][0]["uri"] = Value::String(data_uri(&triangle_bytes()));
    doc
}

/// A scene file referencing `t.gltf` with `extra` lines added to it.
pub fn scene_text(extra: &str) -> String {
    format!(
        "(\n    gltf: (path: \"t.gltf\"{extra}),\n    medium: (rayleigh: (0.0058, 0.0135, 0.0331), mie: 0.02),\n    shadow: (size: 512),\n    ambient: 0.03,\n)\n"
    )
}

/// A fresh directory named after the test.
pub fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("epigraph-gltf-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temporary directory");
    d
}

/// Writes `gltf` (JSON text) as `t.gltf` and `scene` as `s.ron` into a directory of its own,
/// and loads the scene.
pub fn load_with(name: &str, gltf: &str, scene: &str) -> (PathBuf, Result<Scene, Errors>) {
    let d = dir(name);
    std::fs::write(d.join("t.gltf"), gltf).expect("write glTF");
    std::fs::write(d.join("s.ron"), scene).expect("write scene");
    let result = load(&d.join("s.ron"));
    (d, result)
}

/// The one error loading `doc` gives, as `file:line:column: message`, with the temporary
/// directory cut off the front.
pub fn error_of(name: &str, doc: &Value) -> String {
    let (d, r) = load_with(name, &doc.to_string(), &scene_text(""));
    let errors = r.expect_err("the changed glTF is rejected");
    assert_eq!(errors.list().len(), 1, "{errors}");
    errors.to_string().replace(&format!("{}/", d.display()), "")
}
