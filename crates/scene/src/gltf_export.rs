//! A scene as glTF 2.0 JSON: what a rasteriser draws ([`Scene::raster_meshes`]) with its
//! materials (alpha modes and base-colour textures, as PNG data URIs, with the meshes'
//! texture coordinates), the camera and every light (`KHR_lights_punctual`, photometric units),
//! in one `.gltf` file whose buffer is embedded as a base64 data URI. [`crate::gltf_load`] reads it
//! back to the same meshes, materials, camera and lights (within f32 rounding).

use crate::base64;
use crate::gltf_load::LUMENS_PER_WATT;
use crate::light::{up_hint, Light, LightKind};
use crate::mesh::{AlphaMode, MeshSet, Texture};
use crate::Scene;
use glam::{DMat4, DVec3};
use serde_json::{json, Value};

/// glTF `bufferView.target` of vertex attributes and of indices.
const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;
/// glTF `accessor.componentType` of f32 and u32.
const FLOAT: u32 = 5126;
const UNSIGNED_INT: u32 = 5125;

/// A spot light's glTF inner cone over its outer: glTF needs inner < outer; this keeps the
/// falloff a hard edge, like the scene's cone.
pub const SPOT_INNER_FRACTION: f64 = 0.999;

/// A mesh's accessors: positions, normals, indices and, when it has them, texture
/// coordinates.
type Accessors = (usize, usize, usize, Option<usize>);

/// The one buffer and its views and accessors, growing as arrays are added.
#[derive(Default)]
struct Arrays {
    bytes: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
}

impl Arrays {
    /// Adds a vertex attribute of `N` floats (`kind`: `VEC2`, `VEC3`), returning its
    /// accessor.
    fn floats<T: bytemuck::Pod>(&mut self, v: &[T], kind: &str) -> usize {
        self.push(bytemuck::cast_slice(v), v.len(), kind, FLOAT, ARRAY_BUFFER)
    }

    /// Adds an array of `count` elements of `kind` (`VEC3`, `SCALAR`), returning its accessor.
    fn push(
        &mut self,
        data: &[u8],
        count: usize,
        kind: &str,
        component: u32,
        target: u32,
    ) -> usize {
        let mut accessor = json!({
            "bufferView": self.views.len(),
            "componentType": component,
            "count": count,
            "type": kind,
        });
        self.views.push(json!({
            "buffer": 0,
            "byteOffset": self.bytes.len(),
            "byteLength": data.len(),
            "target": target,
        }));
        self.bytes.extend_from_slice(data);
        if kind == "VEC3" {
            // glTF requires POSITION bounds; NORMAL takes them too, harmlessly.
            let v: &[[f32; 3]] = bytemuck::cast_slice(data);
            let lo = v.iter().fold([f32::MAX; 3], |a, p| {
                std::array::from_fn(|k| a[k].min(p[k]))
            });
            let hi = v.iter().fold([f32::MIN; 3], |a, p| {
                std::array::from_fn(|k| a[k].max(p[k]))
            });
            accessor["min"] = json!(lo);
            accessor["max"] = json!(hi);
        }
        self.accessors.push(accessor);
        self.accessors.len() - 1
    }
}

/// The scene as glTF JSON text.
pub fn to_gltf(scene: &Scene) -> String {
    let set = scene.raster_meshes();
    let mut arrays = Arrays::default();
    let mut meshes = Vec::new();
    let mut nodes = Vec::new();
    // One glTF mesh per mesh and material an instance pairs (glTF binds materials to meshes).
    let mut pairs: Vec<(usize, usize)> = Vec::new();
    let mut geometry: Vec<Option<Accessors>> = vec![None; set.meshes.len()];
    for instance in &set.instances {
        let key = (instance.mesh, instance.material);
        let index = pairs.iter().position(|p| *p == key).unwrap_or_else(|| {
            let m = &set.meshes[instance.mesh];
            let (pos, nrm, idx, uv) = *geometry[instance.mesh].get_or_insert_with(|| {
                (
                    arrays.floats(&m.positions, "VEC3"),
                    arrays.floats(&m.normals, "VEC3"),
                    arrays.push(
                        bytemuck::cast_slice(&m.indices),
                        m.indices.len(),
                        "SCALAR",
                        UNSIGNED_INT,
                        ELEMENT_ARRAY_BUFFER,
                    ),
                    (!m.texcoords.is_empty()).then(|| arrays.floats(&m.texcoords, "VEC2")),
                )
            });
            let mut attributes = json!({ "POSITION": pos, "NORMAL": nrm });
            if let Some(uv) = uv {
                attributes["TEXCOORD_0"] = json!(uv);
            }
            meshes.push(json!({
                "name": m.name,
                "primitives": [{
                    "attributes": attributes,
                    "indices": idx,
                    "material": instance.material,
                    "mode": 4,
                }],
            }));
            pairs.push(key);
            pairs.len() - 1
        });
        nodes.push(json!({ "mesh": index, "matrix": columns(instance.world) }));
    }
    let camera = &scene.camera;
    nodes.push(json!({ "camera": 0, "matrix": columns(camera.view().inverse()) }));
    // One node per light, in the scene's order, which is the order a scene reading it takes.
    for (k, l) in scene.lights().enumerate() {
        nodes.push(json!({
            "extensions": { "KHR_lights_punctual": { "light": k } },
            "matrix": columns(light_world(l)),
        }));
    }
    let lights: Vec<Value> = scene.lights().map(light).collect();
    let mut doc = json!({
        "asset": { "version": "2.0", "generator": "epigraph export-gltf" },
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": { "KHR_lights_punctual": { "lights": lights } },
        "scene": 0,
        "scenes": [{ "nodes": (0..nodes.len()).collect::<Vec<_>>() }],
        "nodes": nodes,
        "meshes": meshes,
        "materials": materials(&set),
        "cameras": [{
            "type": "perspective",
            "perspective": {
                "yfov": camera.fov_y,
                "znear": camera.near,
                "zfar": camera.far,
            },
        }],
    });
    if !set.textures.is_empty() {
        doc["images"] = set.textures.iter().map(image).collect();
        doc["textures"] = (0..set.textures.len())
            .map(|i| json!({ "source": i }))
            .collect();
    }
    if !arrays.bytes.is_empty() {
        doc["buffers"] = json!([{
            "byteLength": arrays.bytes.len(),
            "uri": format!("data:application/octet-stream;base64,{}", base64::encode(&arrays.bytes)),
        }]);
        doc["bufferViews"] = Value::Array(arrays.views);
        doc["accessors"] = Value::Array(arrays.accessors);
    }
    let mut text = serde_json::to_string_pretty(&doc).unwrap_or_default();
    text.push('\n');
    text
}

/// A matrix as glTF writes it: 16 numbers, column after column.
fn columns(m: DMat4) -> Vec<f64> {
    m.to_cols_array().to_vec()
}

fn materials(set: &MeshSet) -> Vec<Value> {
    set.materials
        .iter()
        .map(|m| {
            let [r, g, b] = m.base_color;
            let mut out = json!({
                "pbrMetallicRoughness": {
                    "baseColorFactor": [r, g, b, m.alpha],
                    "metallicFactor": 0.0,
                    "roughnessFactor": 1.0,
                },
                "emissiveFactor": m.emissive,
            });
            if let Some(t) = m.texture {
                out["pbrMetallicRoughness"]["baseColorTexture"] = json!({ "index": t });
            }
            match m.alpha_mode {
                AlphaMode::Opaque => {}
                AlphaMode::Mask(cutoff) => {
                    out["alphaMode"] = json!("MASK");
                    out["alphaCutoff"] = json!(cutoff);
                }
                AlphaMode::Blend => out["alphaMode"] = json!("BLEND"),
            }
            out
        })
        .collect()
}

/// A texture as a glTF image: its texels as a PNG data URI.
fn image(t: &Texture) -> Value {
    let mut png = std::io::Cursor::new(Vec::new());
    let encoded = image::RgbaImage::from_raw(t.width, t.height, t.rgba.clone())
        .map(|img| img.write_to(&mut png, image::ImageFormat::Png));
    let uri = match encoded {
        Some(Ok(())) => format!("data:image/png;base64,{}", base64::encode(png.get_ref())),
        // A texture whose texels do not fill it cannot come from loading: none is written.
        _ => String::new(),
    };
    json!({ "name": t.name, "uri": uri })
}

/// The light node's world matrix: at the light (the shadow box's centre for a directional
/// light), its -Z along the light's axis.
fn light_world(light: &Light) -> DMat4 {
    let eye = match light.kind {
        LightKind::Point { position, .. } | LightKind::Spot { position, .. } => position,
        LightKind::Directional { shadow_center, .. } => shadow_center,
    };
    let axis = light.kind.axis();
    DMat4::look_at_rh(eye, eye + axis, up_hint(axis)).inverse()
}

/// The glTF light: colour normalised to its largest channel, intensity in candela (point,
/// spot) or lux (directional).
fn light(light: &Light) -> Value {
    let peak = light.radiance.max_element();
    let color = if peak > 0.0 {
        light.radiance / peak
    } else {
        DVec3::ONE
    };
    let mut out = json!({
        "color": color.to_array(),
        "intensity": peak * LUMENS_PER_WATT,
    });
    match light.kind {
        LightKind::Point { .. } => out["type"] = json!("point"),
        LightKind::Spot {
            cone_half_angle, ..
        } => {
            out["type"] = json!("spot");
            out["spot"] = json!({
                "innerConeAngle": cone_half_angle * SPOT_INNER_FRACTION,
                "outerConeAngle": cone_half_angle,
            });
        }
        LightKind::Directional { .. } => out["type"] = json!("directional"),
    }
    out
}
