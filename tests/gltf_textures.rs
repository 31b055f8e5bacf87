//! glTF base-colour textures and alpha masks through the rasterised scene passes (64x36,
//! lavapipe profile):
//! - `a_textured_quad_shows_its_texels`: a quad facing the camera under a sun of pi W/m^2
//!   along the view, with a 2x2 texture (red, green, blue, sRGB grey 128): the camera pass's
//!   radiance at each quadrant's centre is the texel's linear colour (within 2%);
//! - `a_blended_quad_lies_over_the_background_without_depth`: a white quad of alpha 0.5
//!   (`BLEND`) over the black background: radiance 0.5 (within 2%), camera depth left at 1;
//! - `a_masked_caster_lets_the_light_through_its_holes`: a quad with a checker alpha texture
//!   (2x2, alpha 1, 0, 0, 1) above a floor, the sun straight down: the shadow-map texels at
//!   the quad's depth are half as many with `MASK` as with `OPAQUE` (within 15%).

use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::{Gpu, Readback};
use std::path::PathBuf;
use std::sync::OnceLock;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn gpu() -> &'static Gpu {
    static GPU: OnceLock<Gpu> = OnceLock::new();
    GPU.get_or_init(|| {
        open_gpu(wgpu::Features::FLOAT32_FILTERABLE | wgpu::Features::FLOAT32_BLENDABLE)
            .unwrap_or_else(|e| panic!("GPU tests need an adapter: {e}"))
    })
}

/// A PNG of 2x2 RGBA texels.
fn png(rgba: &[u8; 16]) -> Vec<u8> {
    let img = image::RgbaImage::from_raw(2, 2, rgba.to_vec()).expect("texels");
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png)
        .expect("encode PNG");
    out.into_inner()
}

/// Little-endian bytes of `v`.
fn floats(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_le_bytes()).collect()
}

/// A glTF file: `nodes` (JSON each) placing mesh 0 (4 vertices in the XY plane from (-1, -1)
/// to (1, 1) facing +Z, texture coordinates (0, 0) at the top left, `material` with the
/// texture `texture`) or mesh 1 (the same quad, grey), then a camera node and a sun node
/// (`camera`, `sun`: their transforms) of pi W/m^2.
fn gltf(texture: &[u8], material: &str, nodes: &[&str], camera: &str, sun: &str) -> String {
    let all: Vec<String> = (0..nodes.len() + 2).map(|i| i.to_string()).collect();
    let (roots, nodes) = (all.join(", "), nodes.join(", "));
    let mut bin = floats(&[
        -1.0, 1.0, 0.0, -1.0, -1.0, 0.0, 1.0, -1.0, 0.0, 1.0, 1.0, 0.0,
    ]);
    bin.extend(floats(&[0.0, 0.0, 1.0].repeat(4)));
    bin.extend(floats(&[0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 0.0]));
    for i in [0u16, 1, 2, 0, 2, 3] {
        bin.extend(i.to_le_bytes());
    }
    let b64 = epigraph_scene::base64::encode;
    format!(
        r#"{{
  "asset": {{ "version": "2.0" }},
  "scene": 0,
  "scenes": [{{ "nodes": [{roots}] }}],
  "nodes": [ {nodes}, {{ "camera": 0, {camera} }},
             {{ {sun}, "extensions": {{ "KHR_lights_punctual": {{ "light": 0 }} }} }} ],
  "cameras": [{{ "type": "perspective", "perspective": {{ "yfov": 0.8, "znear": 0.1, "zfar": 40 }} }}],
  "extensionsUsed": ["KHR_lights_punctual"],
  "extensions": {{ "KHR_lights_punctual": {{ "lights": [
    {{ "type": "directional", "intensity": {lux} }} ] }} }},
  "images": [{{ "uri": "data:image/png;base64,{png}" }}],
  "textures": [{{ "source": 0 }}],
  "materials": [ {material}, {{ "pbrMetallicRoughness": {{ "baseColorFactor": [0.5, 0.5, 0.5, 1] }} }} ],
  "meshes": [
    {{ "primitives": [{{ "attributes": {{ "POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2 }}, "indices": 3, "material": 0 }}] }},
    {{ "primitives": [{{ "attributes": {{ "POSITION": 0, "NORMAL": 1 }}, "indices": 3, "material": 1 }}] }}
  ],
  "accessors": [
    {{ "bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0] }},
    {{ "bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3" }},
    {{ "bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2" }},
    {{ "bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR" }}
  ],
  "bufferViews": [
    {{ "buffer": 0, "byteOffset": 0, "byteLength": 48 }},
    {{ "buffer": 0, "byteOffset": 48, "byteLength": 48 }},
    {{ "buffer": 0, "byteOffset": 96, "byteLength": 32 }},
    {{ "buffer": 0, "byteOffset": 128, "byteLength": 12 }}
  ],
  "buffers": [{{ "byteLength": {len}, "uri": "data:application/octet-stream;base64,{bin}" }}]
}}"#,
        lux = 683.0 * std::f64::consts::PI,
        png = b64(texture),
        len = bin.len(),
        bin = b64(&bin),
    )
}

/// The scene referencing `gltf` in a directory named after the test, through one frame of
/// the rasterised brute force at 64x36.
fn frame(name: &str, gltf: &str) -> FrameDriver {
    let dir = std::env::temp_dir().join(format!("epigraph-textures-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temporary directory");
    std::fs::write(dir.join("t.gltf"), gltf).expect("write glTF");
    let scene_file = dir.join("s.ron");
    std::fs::write(
        &scene_file,
        "(gltf: (path: \"t.gltf\"), medium: (rayleigh: (1e-7, 1e-7, 1e-7), mie: 0.0), shadow: (size: 256), ambient: 0.0)",
    )
    .expect("write scene");
    let scene = epigraph_scene::load(&scene_file).unwrap_or_else(|e| panic!("{e}"));
    let root = repo();
    let profile = ParamSet::profile(&root.join("graphs/profiles.ron"), "lavapipe").unwrap();
    let mut spec = FrameSpec::new(&root, Variant::by_name("brute_force").unwrap());
    spec.params = profile.with("screen.w", 64.0).with("screen.h", 36.0);
    let mut driver = FrameDriver::new(gpu(), &scene, &spec).unwrap_or_else(|e| panic!("{e}"));
    driver.run_frame().unwrap_or_else(|e| panic!("{e}"));
    driver
}

fn texel(r: &Readback, x: u32, y: u32) -> [f32; 3] {
    let i = ((y * r.width + x) * r.channels) as usize;
    [r.data[i], r.data[i + 1], r.data[i + 2]]
}

#[test]
fn a_textured_quad_shows_its_texels() {
    let texels = [
        255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 128, 128, 128, 255,
    ];
    // The quad 2 m wide, the camera 3 m in front: yfov 0.8 sees 2 x 3 x tan(0.4) = 2.5 m,
    // so the quad spans 36 x 2 / 2.5 = 28.5 rows around the centre.
    let doc = gltf(
        &png(&texels),
        r#"{ "pbrMetallicRoughness": { "baseColorTexture": { "index": 0 } } }"#,
        &[r#"{ "mesh": 0 }"#],
        r#""translation": [0, 0, 3]"#,
        r#""translation": [0, 0, 5]"#,
    );
    let d = frame("quad", &doc);
    let r = d.read("scene_radiance").unwrap_or_else(|e| panic!("{e}"));
    let grey = ((128.0f32 / 255.0 + 0.055) / 1.055).powf(2.4);
    let quarter = 28.5 / 4.0;
    for ((dx, dy), want) in [
        ((-1.0, -1.0), [1.0, 0.0, 0.0]),
        ((1.0, -1.0), [0.0, 1.0, 0.0]),
        ((-1.0, 1.0), [0.0, 0.0, 1.0]),
        ((1.0, 1.0), [grey; 3]),
    ] {
        let x = (32.0 + dx * quarter) as u32;
        let y = (18.0 + dy * quarter) as u32;
        let got = texel(&r, x, y);
        for k in 0..3 {
            assert!(
                (got[k] - want[k]).abs() <= 0.02 * want[k].max(0.05),
                "pixel ({x}, {y}): {got:?}, want {want:?}"
            );
        }
    }
}

#[test]
fn a_blended_quad_lies_over_the_background_without_depth() {
    let doc = gltf(
        &png(&[255; 16]),
        r#"{ "alphaMode": "BLEND", "pbrMetallicRoughness": { "baseColorFactor": [1, 1, 1, 0.5] } }"#,
        &[r#"{ "mesh": 0 }"#],
        r#""translation": [0, 0, 3]"#,
        r#""translation": [0, 0, 5]"#,
    );
    let d = frame("blend", &doc);
    let r = d.read("scene_radiance").unwrap_or_else(|e| panic!("{e}"));
    let depth = d.read("camera_depth").unwrap_or_else(|e| panic!("{e}"));
    let got = texel(&r, 32, 18);
    assert!(
        got.iter().all(|c| (c - 0.5).abs() <= 0.01),
        "radiance {got:?}"
    );
    assert_eq!(depth.data[(18 * depth.width + 32) as usize], 1.0);
}

/// Shadow-map texels nearer the light than the floor: those the raised quad covers.
fn caster_texels(mode: &str) -> usize {
    let checker = [
        255, 255, 255, 255, 255, 255, 255, 0, 255, 255, 255, 0, 255, 255, 255, 255,
    ];
    let material = format!(
        r#"{{ "alphaMode": "{mode}", "pbrMetallicRoughness": {{ "baseColorTexture": {{ "index": 0 }} }} }}"#
    );
    // The textured quad lies flat 1 m up, the grey floor (scaled by 4) at 0; both face up.
    let nodes = [
        r#"{ "mesh": 0, "translation": [0, 1, 0], "rotation": [-0.70710678, 0, 0, 0.70710678] }"#,
        r#"{ "mesh": 1, "scale": [4, 4, 1], "rotation": [-0.70710678, 0, 0, 0.70710678] }"#,
    ];
    let doc = gltf(
        &png(&checker),
        &material,
        &nodes,
        r#""translation": [0, 6, 8], "rotation": [-0.3826834, 0, 0, 0.9238795]"#,
        r#""translation": [0, 10, 0], "rotation": [-0.70710678, 0, 0, 0.70710678]"#,
    );
    let d = frame(&format!("mask-{mode}"), &doc);
    let map = d.read("shadow_map").unwrap_or_else(|e| panic!("{e}"));
    let floor = map
        .data
        .iter()
        .copied()
        .fold(0.0f32, |m, v| if v < 1.0 { m.max(v) } else { m });
    map.data.iter().filter(|v| **v < floor - 1e-3).count()
}

#[test]
fn a_masked_caster_lets_the_light_through_its_holes() {
    let opaque = caster_texels("OPAQUE");
    let masked = caster_texels("MASK");
    assert!(opaque > 100, "the quad covers {opaque} shadow-map texels");
    let ratio = masked as f64 / opaque as f64;
    assert!(
        (ratio - 0.5).abs() < 0.15 * 0.5 + 0.05,
        "masked {masked} of opaque {opaque} texels"
    );
}
