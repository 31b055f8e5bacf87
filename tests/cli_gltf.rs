//! `epigraph render --scene FILE.gltf`: a glTF file opened as the scene by itself, 64x36 on
//! lavapipe.
//!
//! What each test checks:
//! - `a_gltf_file_renders_as_the_scene`: the colonnade exported to glTF renders (exit 0, a
//!   64x36 PNG) and stderr names the glTF light used
//! - `a_gltf_file_without_a_camera_says_what_to_add`: exit 1 at `c.gltf:1:1` asking for a
//!   camera node

mod cli_support;

use cli_support::{epigraph, scratch, text};
use std::path::Path;

/// The shipped colonnade exported to `dir/c.gltf`.
fn exported(dir: &Path) -> std::path::PathBuf {
    let gltf = dir.join("c.gltf");
    let out = epigraph(&[
        "export-gltf",
        "--scene",
        "graphs/scenes/spot_colonnade.ron",
        "--out",
        gltf.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    gltf
}

#[test]
fn a_gltf_file_renders_as_the_scene() {
    let dir = scratch("gltf_scene");
    let gltf = exported(&dir);
    let png = dir.join("r.png");
    let out = epigraph(&[
        "render",
        "--scene",
        gltf.to_str().unwrap(),
        "--profile",
        "lavapipe",
        "--size",
        "64x36",
        "--out",
        png.to_str().unwrap(),
    ]);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(stderr.contains("c.gltf: glTF light 0"), "{stderr}");
    assert!(stderr.contains("of 1 used"), "{stderr}");
    let img = image::open(&png).expect("the PNG").to_rgba8();
    assert_eq!(img.dimensions(), (64, 36));
}

#[test]
fn a_gltf_file_without_a_camera_says_what_to_add() {
    let dir = scratch("gltf_no_camera");
    let gltf = exported(&dir);
    let mut doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&gltf).unwrap()).unwrap();
    for node in doc["nodes"].as_array_mut().unwrap() {
        node.as_object_mut().unwrap().remove("camera");
    }
    std::fs::write(&gltf, doc.to_string()).unwrap();
    let out = epigraph(&[
        "render",
        "--scene",
        gltf.to_str().unwrap(),
        "--size",
        "64x36",
    ]);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains(
            "c.gltf:1:1: the glTF file places no camera: add a node with a perspective camera"
        ),
        "{stderr}"
    );
}
