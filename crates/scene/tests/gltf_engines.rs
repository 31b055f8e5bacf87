//! glTF as engines export it: required extensions that are read, ignored (one note each) or
//! refused, quantised attributes, base-colour textures and alpha modes, and every light.

mod gltf_support;

use epigraph_scene::mesh::AlphaMode;
use gltf_support::{data_uri, error_of, good, load_with, scene_text};
use serde_json::{json, Value};

fn loaded(name: &str, doc: &Value) -> epigraph_scene::Scene {
    let (_, r) = load_with(name, &doc.to_string(), &scene_text(""));
    r.unwrap_or_else(|e| panic!("{e}"))
}

/// A PNG of `w x h` RGBA texels.
fn png(w: u32, h: u32, rgba: &[u8]) -> Vec<u8> {
    let img = image::RgbaImage::from_raw(w, h, rgba.to_vec()).expect("texels");
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png)
        .expect("encode PNG");
    out.into_inner()
}

/// `good()` with its triangle given texture coordinates (set 0: (0,0), (1,0), (0,1)) and a
/// base colour texture of `image` bytes.
fn textured(image: &[u8]) -> Value {
    let mut bytes = gltf_support::triangle_bytes();
    bytes.extend_from_slice(&[0, 0]); // pad to 4 bytes
    for v in [0.0f32, 0.0, 1.0, 0.0, 0.0, 1.0] {
        bytes.extend_from_slice(&v.to_le_bytes());
    }
    let mut doc = good();
    doc["buffers"][0] = json!({ "byteLength": bytes.len(), "uri": data_uri(&bytes) });
    doc["bufferViews"]
        .as_array_mut()
        .expect("views")
        .push(json!({ "buffer": 0, "byteOffset": 44, "byteLength": 24 }));
    doc["accessors"]
        .as_array_mut()
        .expect("accessors")
        .push(json!({ "bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2" }));
    doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = json!(2);
    doc["images"] = json!([{ "name": "checker", "uri": format!("data:image/png;base64,{}", epigraph_scene::base64::encode(image)) }]);
    doc["textures"] = json!([{ "source": 0 }]);
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = json!({ "index": 0 });
    doc
}

#[test]
fn harmless_required_extensions_are_noted_once_each() {
    let mut doc = good();
    doc["extensionsRequired"] = json!(["KHR_materials_sheen", "KHR_lights_punctual"]);
    doc["extensionsUsed"] = json!([
        "KHR_materials_sheen",
        "KHR_lights_punctual",
        "KHR_materials_variants",
        "KHR_texture_transform"
    ]);
    doc["materials"][0]["extensions"] =
        json!({ "KHR_materials_sheen": { "sheenColorFactor": [1, 1, 1] } });
    let s = loaded("harmless", &doc);
    let ignored: Vec<_> = s.notes.iter().filter(|n| n.contains("ignored")).collect();
    assert_eq!(ignored.len(), 2, "{:?}", s.notes);
    assert!(ignored[0].contains("glTF extension KHR_materials_sheen ignored"));
    assert!(ignored[1].contains("glTF extension KHR_materials_variants ignored"));
    assert!(
        s.notes
            .iter()
            .any(|n| n.ends_with("glTF light 0 `sun` of 1 used")),
        "{:?}",
        s.notes
    );
}

#[test]
fn geometry_changing_extensions_are_errors_naming_them() {
    for name in [
        "EXT_mesh_gpu_instancing",
        "KHR_draco_mesh_compression",
        "EXT_meshopt_compression",
        "KHR_texture_basisu",
        "VENDOR_unheard_of",
    ] {
        let mut doc = good();
        doc["extensionsRequired"] = json!([name]);
        doc["extensionsUsed"] = json!([name]);
        let e = error_of(&format!("refused-{name}"), &doc);
        assert!(
            e.starts_with(&format!(
                "t.gltf:1:1: extensionsRequired[0]: the file requires {name}, which is not supported: "
            )),
            "{e}"
        );
    }
}

#[test]
fn emissive_strength_scales_the_emission() {
    let mut doc = good();
    doc["extensionsRequired"] = json!(["KHR_materials_emissive_strength"]);
    doc["extensionsUsed"] = json!(["KHR_materials_emissive_strength", "KHR_lights_punctual"]);
    doc["materials"][0]["extensions"] =
        json!({ "KHR_materials_emissive_strength": { "emissiveStrength": 4.0 } });
    let s = loaded("strength", &doc);
    assert_eq!(s.meshes.materials[0].emissive, [0.0, 0.0, 8.0]);
}

#[test]
fn every_light_is_checked_and_the_one_used_is_named() {
    let mut doc = good();
    doc["extensions"]["KHR_lights_punctual"]["lights"]
        .as_array_mut()
        .expect("lights")
        .extend([
            json!({ "name": "lamp", "type": "point", "intensity": 683 }),
            json!({ "type": "spot", "intensity": 683, "spot": { "outerConeAngle": 0.5 } }),
        ]);
    doc["nodes"].as_array_mut().expect("nodes").push(
        json!({ "translation": [0, 3, 0], "extensions": { "KHR_lights_punctual": { "light": 1 } } }),
    );
    doc["scenes"][0]["nodes"] = json!([0, 2, 4, 3]);
    let s = loaded("lights", &doc);
    assert!(
        s.notes
            .iter()
            .any(|n| n.ends_with("glTF light 1 `lamp` of 3 used")),
        "{:?}",
        s.notes
    );
    // An unplaced light's numbers are checked too.
    doc["extensions"]["KHR_lights_punctual"]["lights"][2]["intensity"] = json!(-5);
    let e = error_of("bad-unplaced-light", &doc);
    assert!(e.contains("light 2: intensity -5 must be"), "{e}");
}

/// The triangle of `good()` quantised: positions as `component` integers (each vertex padded
/// to 4 bytes, as glTF asks of vertex attributes) scaled by `step` in the node, normals as
/// normalized bytes.
fn quantised(component: u32, normalized: bool, step: f64) -> Value {
    // The integer standing for 1 m (before the node's scale of 2).
    let (q, width): (i64, usize) = match (component, normalized) {
        (5120, true) => (127, 1),
        (5121, true) => (255, 1),
        (5120 | 5121, false) => (100, 1),
        (5122, true) => (32767, 2),
        (5123, true) => (65535, 2),
        _ => (1000, 2),
    };
    let stride = if width == 1 { 4 } else { 8 };
    let mut bytes = Vec::new();
    for vertex in [[0, 0, 0], [q, 0, 0], [0, q, 0]] {
        for v in vertex {
            bytes.extend_from_slice(&v.to_le_bytes()[..width]);
        }
        bytes.resize(bytes.len().next_multiple_of(stride), 0);
    }
    let normals_at = bytes.len();
    for _ in 0..3 {
        bytes.extend_from_slice(&[0, 0, 127, 0]);
    }
    let indices_at = bytes.len();
    for i in [0u16, 1, 2] {
        bytes.extend_from_slice(&i.to_le_bytes());
    }
    let mut doc = good();
    doc["extensionsRequired"] = json!(["KHR_mesh_quantization"]);
    doc["extensionsUsed"] = json!(["KHR_mesh_quantization", "KHR_lights_punctual"]);
    doc["buffers"][0] = json!({ "byteLength": bytes.len(), "uri": data_uri(&bytes) });
    doc["bufferViews"] = json!([
        { "buffer": 0, "byteOffset": 0, "byteLength": 3 * stride, "byteStride": stride },
        { "buffer": 0, "byteOffset": normals_at, "byteLength": 12, "byteStride": 4 },
        { "buffer": 0, "byteOffset": indices_at, "byteLength": 6 }
    ]);
    doc["accessors"] = json!([
        { "bufferView": 0, "componentType": component, "normalized": normalized, "count": 3,
          "type": "VEC3", "min": [0, 0, 0], "max": [q, q, 0] },
        { "bufferView": 1, "componentType": 5120, "normalized": true, "count": 3, "type": "VEC3" },
        { "bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR" }
    ]);
    doc["meshes"][0]["primitives"][0]["attributes"] = json!({ "POSITION": 0, "NORMAL": 1 });
    doc["meshes"][0]["primitives"][0]["indices"] = json!(2);
    doc["nodes"][1]["scale"] = json!([2.0 * step, 2.0 * step, 2.0 * step]);
    doc
}

#[test]
fn quantised_positions_and_normals_match_the_float_original() {
    let float = loaded("float", &good());
    let want = float.meshes.bounds().expect("instances");
    for (component, normalized, step) in [
        (5120, true, 1.0),
        (5121, true, 1.0),
        (5122, true, 1.0),
        (5123, true, 1.0),
        (5120, false, 0.01),
        (5121, false, 0.01),
        (5122, false, 0.001),
        (5123, false, 0.001),
    ] {
        let s = loaded(
            &format!("quant-{component}-{normalized}"),
            &quantised(component, normalized, step),
        );
        let got = s.meshes.bounds().expect("instances");
        let quantum = 2.0 / 127.0;
        assert!(
            (got.0 - want.0).abs().max_element() < quantum
                && (got.1 - want.1).abs().max_element() < quantum,
            "{component} {normalized}: {got:?} against {want:?}"
        );
        let n = glam::Vec3::from(s.meshes.meshes[0].normals[0]);
        assert!((n - glam::Vec3::Z).length() < 1e-6, "{n}");
    }
    // A float normal accessor stays accepted; an unnormalized byte normal is not.
    let mut doc = quantised(5120, true, 1.0);
    doc["accessors"][1]["normalized"] = json!(false);
    let e = error_of("plain-byte-normal", &doc);
    assert!(
        e.contains("accessor 1: expected FLOAT, or normalized BYTE or SHORT Vec3, found I8 Vec3"),
        "{e}"
    );
}

#[test]
fn base_colour_textures_are_decoded_with_their_coordinates() {
    let texels = [
        255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 128, 255, 255, 255, 0,
    ];
    let s = loaded("texture", &textured(&png(2, 2, &texels)));
    let set = &s.meshes;
    assert_eq!(set.textures.len(), 1);
    assert_eq!((set.textures[0].width, set.textures[0].height), (2, 2));
    assert_eq!(set.textures[0].rgba, texels);
    assert_eq!(set.materials[0].texture, Some(0));
    assert_eq!(
        set.meshes[0].texcoords,
        vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]
    );
    // KHR_texture_transform: scale 2, then offset 0.5.
    let mut doc = textured(&png(2, 2, &texels));
    doc["extensionsRequired"] = json!(["KHR_texture_transform"]);
    doc["extensionsUsed"] = json!(["KHR_texture_transform", "KHR_lights_punctual"]);
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] =
        json!({ "KHR_texture_transform": { "offset": [0.5, 0.25], "scale": [2, 4] } });
    let s = loaded("transform", &doc);
    assert_eq!(
        s.meshes.meshes[0].texcoords,
        vec![[0.5, 0.25], [2.5, 0.25], [0.5, 4.25]]
    );
}

#[test]
fn alpha_modes_and_cutoffs_are_read() {
    let mut doc = good();
    let opaque = loaded("opaque", &doc).meshes.flatten();
    assert!(!opaque.draws[0].masked && opaque.draws[0].casts_shadows);
    doc["materials"][0]["alphaMode"] = json!("MASK");
    let masked = loaded("mask", &doc);
    assert_eq!(masked.meshes.materials[0].alpha_mode, AlphaMode::Mask(0.5));
    // A masked caster is drawn apart (the solid ones skip the texture test).
    let flat = masked.meshes.flatten();
    assert!(flat.draws[0].masked && flat.draws[0].casts_shadows);
    doc["materials"][0]["alphaCutoff"] = json!(0.25);
    assert_eq!(
        loaded("cutoff", &doc).meshes.materials[0].alpha_mode,
        AlphaMode::Mask(0.25)
    );
    doc["materials"][0]["alphaMode"] = json!("BLEND");
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = json!([1, 1, 1, 0.5]);
    let s = loaded("blend", &doc);
    assert_eq!(s.meshes.materials[0].alpha_mode, AlphaMode::Blend);
    assert_eq!(s.meshes.materials[0].alpha, 0.5);
    // Blended instances go last and cast no shadow.
    let flat = s.meshes.flatten();
    assert!(flat.draws[0].blended && !flat.draws[0].casts_shadows && !flat.draws[0].masked);
}

#[test]
fn bad_images_are_errors_naming_the_image_and_the_material() {
    let mut corrupt = png(2, 2, &[9; 16]);
    let n = corrupt.len();
    corrupt.truncate(n - 20);
    let e = error_of("corrupt", &textured(&corrupt));
    assert!(
        e.starts_with("t.gltf:1:1: material 0: base colour image `checker` (index 0): cannot decode the Png image"),
        "{e}"
    );
    let e = error_of("gif", &textured(b"GIF89a not really"));
    assert!(
        e.starts_with("t.gltf:1:1: material 0: base colour image `checker` (index 0): a Gif image: only PNG and JPEG are supported"),
        "{e}"
    );
    let big = png(9000, 1, &vec![0; 9000 * 4]);
    let e = error_of("big", &textured(&big));
    assert!(
        e.starts_with("t.gltf:1:1: material 0: base colour image `checker` (index 0): larger than 8192 x 8192 texels"),
        "{e}"
    );
    let mut doc = textured(&png(1, 1, &[1, 2, 3, 4]));
    doc["images"][0] = json!({ "uri": "missing%20file.png" });
    let e = error_of("missing", &doc);
    assert!(
        e.starts_with("t.gltf:1:1: material 0: base colour image 0: ")
            && e.contains("missing file.png"),
        "{e}"
    );
}

#[test]
fn a_gltf_file_loads_as_a_scene_by_itself() {
    let d = gltf_support::dir("by-itself");
    let path = d.join("t.gltf");
    std::fs::write(&path, good().to_string()).expect("write glTF");
    let s = epigraph_scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.shadow_size, 1024);
    assert_eq!(s.ambient, 0.03);
    assert_eq!(s.meshes.instances.len(), 1);
    assert!((s.camera.position - glam::DVec3::new(0.0, 1.0, 10.0)).length() < 1e-6);
    let mut doc = good();
    doc["nodes"][3]
        .as_object_mut()
        .expect("node")
        .remove("extensions");
    std::fs::write(&path, doc.to_string()).expect("write glTF");
    let e = epigraph_scene::load(&path)
        .expect_err("no light")
        .to_string()
        .replace(&format!("{}/", d.display()), "");
    assert_eq!(
        e,
        "t.gltf:1:1: the glTF file places no light: add a node with a KHR_lights_punctual light, or open it through a scene file that gives `light` (gltf: (path: ...))"
    );
}

#[test]
fn an_image_in_a_buffer_view_is_decoded() {
    let texels = [
        10, 20, 30, 255, 40, 50, 60, 255, 70, 80, 90, 255, 100, 110, 120, 255,
    ];
    let image = png(2, 2, &texels);
    let mut doc = textured(&image);
    // The PNG appended to the buffer, as a GLB's binary chunk holds it.
    let mut bytes = gltf_support::triangle_bytes();
    bytes.extend_from_slice(&[0, 0]);
    for v in [0.0f32, 0.0, 1.0, 0.0, 0.0, 1.0] {
        bytes.extend_from_slice(&v.to_le_bytes());
    }
    let at = bytes.len();
    bytes.extend_from_slice(&image);
    doc["buffers"][0] = json!({ "byteLength": bytes.len(), "uri": data_uri(&bytes) });
    doc["bufferViews"]
        .as_array_mut()
        .expect("views")
        .push(json!({ "buffer": 0, "byteOffset": at, "byteLength": image.len() }));
    doc["images"][0] = json!({ "name": "packed", "bufferView": 3, "mimeType": "image/png" });
    let s = loaded("view-image", &doc);
    assert_eq!(s.meshes.textures[0].rgba, texels);
    assert_eq!(s.meshes.textures[0].name, "packed");
}
