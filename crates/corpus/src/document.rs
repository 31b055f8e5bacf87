//! A corpus scene's content (parts, materials, textures, the camera and the light) and its
//! glTF 2.0 JSON: one buffer as a base64 data URI, one mesh and node per part, textures as
//! embedded PNG data URIs, the light through `KHR_lights_punctual` in photometric units.

use crate::geometry::Geometry;
use epigraph_scene::base64;
use epigraph_scene::gltf_export::SPOT_INNER_FRACTION;
use epigraph_scene::gltf_load::LUMENS_PER_WATT;
use epigraph_scene::light::up_hint;
use glam::{DMat4, DVec3};
use serde_json::{json, Value};

/// glTF `bufferView.target` of vertex attributes and of indices.
const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;
/// glTF `accessor.componentType` of f32 and u32.
const FLOAT: u32 = 5126;
const UNSIGNED_INT: u32 = 5125;
/// glTF sampler filters and wrap mode.
const LINEAR: u32 = 9729;
const LINEAR_MIPMAP_LINEAR: u32 = 9987;
const REPEAT: u32 = 10497;

/// A surface's look.
#[derive(Debug, Clone, PartialEq)]
pub struct MaterialSpec {
    /// Name in the file.
    pub name: &'static str,
    /// Linear base colour (RGB in [0, 1]); alpha 1.
    pub base_color: [f64; 3],
    /// Index into [`Document::textures`] of the base-colour texture, if any.
    pub texture: Option<usize>,
    /// `Some(cutoff)`: alpha mode MASK with this cutoff (texels below it are holes); the
    /// material is then double-sided.
    pub alpha_cutoff: Option<f64>,
}

impl MaterialSpec {
    /// An opaque untextured material.
    pub const fn plain(name: &'static str, base_color: [f64; 3]) -> Self {
        MaterialSpec {
            name,
            base_color,
            texture: None,
            alpha_cutoff: None,
        }
    }
}

/// A named piece of geometry with one material.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// Mesh and node name.
    pub name: &'static str,
    /// World-space triangles.
    pub geometry: Geometry,
    /// Index into [`Document::materials`].
    pub material: usize,
}

/// A perspective camera looking from `position` at `target`, Y up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraSpec {
    /// Eye position.
    pub position: DVec3,
    /// The point looked at.
    pub target: DVec3,
    /// Vertical field of view, degrees.
    pub fov_y_degrees: f64,
    /// Near plane, metres.
    pub near: f64,
    /// Far plane, metres.
    pub far: f64,
}

/// The light, in the scene file's units (W/sr, W/m^2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LightSpec {
    /// The sun shining along `direction`, `irradiance` W/m^2.
    Directional {
        /// Direction the light travels.
        direction: DVec3,
        /// Irradiance in W/m^2 (times `color`).
        irradiance: f64,
        /// Colour, largest channel 1.
        color: [f64; 3],
    },
    /// A point light at `position` whose shadow frustum looks at `aim`.
    Point {
        /// Position.
        position: DVec3,
        /// The point its -Z (its shadow frustum) looks at.
        aim: DVec3,
        /// Intensity in W/sr (times `color`).
        intensity: f64,
        /// Colour, largest channel 1.
        color: [f64; 3],
    },
    /// A spot light at `position` whose axis passes through `aim`.
    Spot {
        /// Apex.
        position: DVec3,
        /// A point on the cone's axis.
        aim: DVec3,
        /// Intensity in W/sr (times `color`).
        intensity: f64,
        /// The hard cone's half angle, degrees.
        cone_half_angle_degrees: f64,
        /// Colour, largest channel 1.
        color: [f64; 3],
    },
}

/// Everything a corpus glTF file holds.
#[derive(Debug, Clone, PartialEq)]
pub struct Document {
    /// The file's `asset.generator` and scene name.
    pub name: &'static str,
    /// Geometry, one mesh and node each.
    pub parts: Vec<Part>,
    /// Materials the parts use.
    pub materials: Vec<MaterialSpec>,
    /// PNG files the materials' textures use.
    pub textures: Vec<Vec<u8>>,
    /// The camera.
    pub camera: CameraSpec,
    /// The light.
    pub light: LightSpec,
}

/// The file's single binary buffer with a view and an accessor for every array in it.
#[derive(Default)]
struct Buffer {
    accessors: Vec<Value>,
    views: Vec<Value>,
    bytes: Vec<u8>,
}

impl Buffer {
    /// Adds `count` elements of `kind` (little-endian `data`), returning the accessor.
    fn push(&mut self, data: Vec<u8>, count: usize, kind: &str, target: u32) -> usize {
        let component = if target == ELEMENT_ARRAY_BUFFER {
            UNSIGNED_INT
        } else {
            FLOAT
        };
        self.views.push(json!({
            "buffer": 0,
            "byteOffset": self.bytes.len(),
            "byteLength": data.len(),
            "target": target,
        }));
        self.bytes.extend(data);
        self.accessors.push(json!({
            "bufferView": self.views.len() - 1,
            "componentType": component,
            "count": count,
            "type": kind,
        }));
        self.accessors.len() - 1
    }

    /// Float vectors of `N` components; `bounds` adds their min and max (POSITION needs them).
    fn floats<const N: usize>(&mut self, v: &[[f32; N]], bounds: bool) -> usize {
        let data = v.iter().flatten().flat_map(|x| x.to_le_bytes()).collect();
        let i = self.push(data, v.len(), &format!("VEC{N}"), ARRAY_BUFFER);
        if bounds {
            let lo = v.iter().fold([f32::MAX; N], |a, p| {
                std::array::from_fn(|k| a[k].min(p[k]))
            });
            let hi = v.iter().fold([f32::MIN; N], |a, p| {
                std::array::from_fn(|k| a[k].max(p[k]))
            });
            self.accessors[i]["min"] = json!(lo.to_vec());
            self.accessors[i]["max"] = json!(hi.to_vec());
        }
        i
    }

    fn indices(&mut self, v: &[u32]) -> usize {
        let data = v.iter().flat_map(|x| x.to_le_bytes()).collect();
        self.push(data, v.len(), "SCALAR", ELEMENT_ARRAY_BUFFER)
    }
}

/// A data URI of `mime` holding `bytes`.
fn data_uri(mime: &str, bytes: &[u8]) -> String {
    format!("data:{mime};base64,{}", base64::encode(bytes))
}

/// `m` column-major, the order of a glTF node's `matrix`.
fn columns(m: DMat4) -> Vec<f64> {
    m.to_cols_array().to_vec()
}

/// The world matrix of a node at `eye` whose -Z points along `axis`.
fn looking(eye: DVec3, axis: DVec3, up: DVec3) -> DMat4 {
    DMat4::look_at_rh(eye, eye + axis, up).inverse()
}

/// The colour normalised to its largest channel and the factor it was scaled by.
fn normalised(color: [f64; 3], scale: f64) -> ([f64; 3], f64) {
    let peak = color.iter().copied().fold(0.0, f64::max);
    if peak > 0.0 {
        (color.map(|c| c / peak), scale * peak)
    } else {
        ([1.0; 3], 0.0)
    }
}

impl LightSpec {
    /// The glTF light (candela for point and spot, lux for directional) and its node's world
    /// matrix; a directional light's node stands at `center`.
    fn gltf(&self, center: DVec3) -> (Value, DMat4) {
        let (mut light, eye, axis) = match *self {
            LightSpec::Directional {
                direction,
                irradiance,
                color,
            } => (
                light_json("directional", color, irradiance),
                center,
                direction,
            ),
            LightSpec::Point {
                position,
                aim,
                intensity,
                color,
            } => (
                light_json("point", color, intensity),
                position,
                aim - position,
            ),
            LightSpec::Spot {
                position,
                aim,
                intensity,
                cone_half_angle_degrees,
                color,
            } => {
                let mut light = light_json("spot", color, intensity);
                let outer = cone_half_angle_degrees.to_radians();
                light["spot"] = json!({
                    "innerConeAngle": outer * SPOT_INNER_FRACTION,
                    "outerConeAngle": outer,
                });
                (light, position, aim - position)
            }
        };
        let axis = axis.normalize();
        light["name"] = json!("light");
        (light, looking(eye, axis, up_hint(axis)))
    }
}

fn light_json(kind: &str, color: [f64; 3], scale: f64) -> Value {
    let (color, peak) = normalised(color, scale);
    json!({ "type": kind, "color": color, "intensity": peak * LUMENS_PER_WATT })
}

impl Document {
    /// Triangles of every part.
    pub fn triangle_count(&self) -> usize {
        self.parts.iter().map(|p| p.geometry.triangle_count()).sum()
    }

    /// World bounds (min, max) of every part's vertices.
    pub fn bounds(&self) -> (DVec3, DVec3) {
        let points = self.parts.iter().flat_map(|p| &p.geometry.positions);
        points.fold(
            (DVec3::splat(f64::MAX), DVec3::splat(f64::MIN)),
            |(lo, hi), p| {
                let p = DVec3::from(p.map(f64::from));
                (lo.min(p), hi.max(p))
            },
        )
    }

    /// The glTF 2.0 JSON text, deterministic: the same document gives the same bytes.
    pub fn to_gltf(&self) -> String {
        let mut arrays = Buffer::default();
        let mut meshes = Vec::new();
        for part in &self.parts {
            let g = &part.geometry;
            let textured = self.materials[part.material].texture.is_some();
            let mut attributes = json!({
                "POSITION": arrays.floats(&g.positions, true),
                "NORMAL": arrays.floats(&g.normals, false),
            });
            if textured {
                attributes["TEXCOORD_0"] = json!(arrays.floats(&g.uvs, false));
            }
            meshes.push(json!({
                "name": part.name,
                "primitives": [{
                    "attributes": attributes,
                    "indices": arrays.indices(&g.indices),
                    "material": part.material,
                    "mode": 4,
                }],
            }));
        }
        let mut nodes: Vec<Value> = (self.parts.iter().enumerate())
            .map(|(i, p)| json!({ "name": p.name, "mesh": i }))
            .collect();
        let c = &self.camera;
        let view = c.target - c.position;
        nodes.push(json!({
            "name": "camera",
            "camera": 0,
            "matrix": columns(looking(c.position, view, DVec3::Y)),
        }));
        let (lo, hi) = self.bounds();
        let (light, light_world) = self.light.gltf((lo + hi) * 0.5);
        nodes.push(json!({
            "name": "light",
            "extensions": { "KHR_lights_punctual": { "light": 0 } },
            "matrix": columns(light_world),
        }));
        let mut doc = json!({
            "asset": { "version": "2.0", "generator": "epigraph-corpus" },
            "extensionsUsed": ["KHR_lights_punctual"],
            "extensions": { "KHR_lights_punctual": { "lights": [light] } },
            "scene": 0,
            "scenes": [{ "name": self.name, "nodes": (0..nodes.len()).collect::<Vec<_>>() }],
            "nodes": nodes,
            "meshes": meshes,
            "materials": self.materials.iter().map(material).collect::<Vec<_>>(),
            "cameras": [{
                "name": "camera",
                "type": "perspective",
                "perspective": {
                    "yfov": c.fov_y_degrees.to_radians(),
                    "znear": c.near,
                    "zfar": c.far,
                },
            }],
            "buffers": [{
                "byteLength": arrays.bytes.len(),
                "uri": data_uri("application/octet-stream", &arrays.bytes),
            }],
            "bufferViews": arrays.views,
            "accessors": arrays.accessors,
        });
        if !self.textures.is_empty() {
            doc["samplers"] = json!([{
                "magFilter": LINEAR,
                "minFilter": LINEAR_MIPMAP_LINEAR,
                "wrapS": REPEAT,
                "wrapT": REPEAT,
            }]);
            let images = self
                .textures
                .iter()
                .map(|png| json!({ "uri": data_uri("image/png", png) }));
            doc["images"] = Value::Array(images.collect());
            let textures = (0..self.textures.len()).map(|i| json!({ "sampler": 0, "source": i }));
            doc["textures"] = Value::Array(textures.collect());
        }
        let mut text = serde_json::to_string_pretty(&doc).unwrap_or_default();
        text.push('\n');
        text
    }
}

fn material(m: &MaterialSpec) -> Value {
    let [r, g, b] = m.base_color;
    let mut pbr = json!({
        "baseColorFactor": [r, g, b, 1.0],
        "metallicFactor": 0.0,
        "roughnessFactor": 1.0,
    });
    if let Some(texture) = m.texture {
        pbr["baseColorTexture"] = json!({ "index": texture, "texCoord": 0 });
    }
    let mut out = json!({ "name": m.name, "pbrMetallicRoughness": pbr });
    if let Some(cutoff) = m.alpha_cutoff {
        out["alphaMode"] = json!("MASK");
        out["alphaCutoff"] = json!(cutoff);
        out["doubleSided"] = json!(true);
    }
    out
}
