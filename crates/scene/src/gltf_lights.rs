//! A glTF file's `KHR_lights_punctual` lights, every one checked and converted to the scene's
//! units and kept with its name, each at the first node that places it; and the ones a scene
//! without lights of its own takes.

use crate::checker::{num, Checker};
use crate::file::LightDesc;
use crate::gltf_load::{frame, named, pick, InFile, LUMENS_PER_WATT};
use crate::limits::{MAX_LIGHTS, MIN_ANGLE_DEGREES};
use glam::DMat4;
use gltf::khr_lights_punctual::Kind;
use gltf::Document;
use std::path::Path;

/// One light of the file, placed.
#[derive(Debug, Clone, PartialEq)]
pub struct GltfLight {
    /// Its index in the file's `KHR_lights_punctual.lights`.
    pub index: usize,
    /// Its name, if it has one.
    pub name: Option<String>,
    /// The light in the scene's units; a directional light's shadow box is still to fit.
    pub desc: LightDesc,
}

impl GltfLight {
    /// `light 1 `Sun`` or `light 1`, for notes.
    pub fn label(&self) -> String {
        match &self.name {
            Some(n) => format!("light {} `{n}`", self.index),
            None => format!("light {}", self.index),
        }
    }
}

/// Every light of the file checked (placed or not); the placed ones in the order of their
/// first placement (`placed`: light index and node world matrix, in traversal order).
pub(crate) fn read_lights(
    f: &mut InFile,
    doc: &Document,
    placed: &[(usize, DMat4)],
) -> Vec<GltfLight> {
    let mut out: Vec<GltfLight> = Vec::new();
    for &(i, world) in placed {
        if out.iter().any(|l| l.index == i) {
            continue;
        }
        if let Some(desc) = light(f, doc, i, world) {
            let name = doc
                .lights()
                .and_then(|mut l| l.nth(i))
                .and_then(|l| l.name().map(str::to_owned));
            out.push(GltfLight {
                index: i,
                name,
                desc,
            });
        }
    }
    // Lights no node places have no position: check their numbers all the same.
    for l in doc.lights().into_iter().flatten() {
        if !placed.iter().any(|(i, _)| *i == l.index()) {
            light(f, doc, l.index(), DMat4::IDENTITY);
        }
    }
    out
}

/// The lights a scene that gives none takes from `file`: light `index` alone, or else every
/// light of `lights` (the placed ones, checked), at most [`MAX_LIGHTS`]; each used one is
/// named in `notes`. `c` stands at the scene's `gltf` field; `count` is the file's number of
/// lights and `placed` where nodes place them.
pub(crate) fn chosen(
    c: &mut Checker,
    file: &Path,
    index: Option<usize>,
    (count, placed): (usize, &[(usize, DMat4)]),
    lights: &[GltfLight],
    notes: &mut Vec<String>,
) -> Vec<GltfLight> {
    let used: Vec<GltfLight> = if index.is_some() || placed.is_empty() {
        // One light by index, or the error saying the file places none.
        pick(c, "light", index, count, placed)
            .and_then(|(i, _)| lights.iter().find(|l| l.index == i))
            .cloned()
            .into_iter()
            .collect()
    } else if lights.len() > MAX_LIGHTS {
        c.fail(format!(
            "the glTF file {} places {} lights, more than the {MAX_LIGHTS} a scene may have: pick one with `light: k`, or give the scene file `light` or `lights`",
            file.display(),
            lights.len()
        ));
        Vec::new()
    } else {
        lights.to_vec()
    };
    for l in &used {
        notes.push(format!(
            "{}: glTF {} of {count} used",
            file.display(),
            l.label()
        ));
    }
    used
}

fn light(f: &mut InFile, doc: &Document, i: usize, world: DMat4) -> Option<LightDesc> {
    let light = doc.lights()?.nth(i)?;
    let what = named("light", light.name(), i);
    let errors = f.errors.len();
    let intensity = f64::from(light.intensity());
    if !(intensity >= 0.0 && intensity.is_finite()) {
        f.fail(format!(
            "{what}: intensity {intensity} must be a finite number >= 0"
        ));
    }
    let color = light.color().map(f64::from);
    if color.iter().any(|x| !(*x >= 0.0 && x.is_finite())) {
        f.fail(format!(
            "{what}: color {color:?}: every component must be a finite number >= 0"
        ));
    }
    let Some((position, forward, _)) = frame(world) else {
        f.fail(format!("{what}: its node's transform has no direction"));
        return None;
    };
    let (position, target) = (position.to_array(), (position + forward).to_array());
    let power = intensity / LUMENS_PER_WATT;
    let desc = match light.kind() {
        Kind::Point => LightDesc::Point {
            position,
            target,
            shadow_fov_degrees: 120.0,
            intensity: power,
            color,
            casts_shadows: true,
        },
        Kind::Spot {
            outer_cone_angle, ..
        } => {
            let half = f64::from(outer_cone_angle).to_degrees();
            if !(MIN_ANGLE_DEGREES..90.0).contains(&half) {
                f.fail(format!(
                    "{what}: outerConeAngle {outer_cone_angle} rad ({} degrees) must be in [{} degrees, pi / 2)",
                    num(half),
                    num(MIN_ANGLE_DEGREES)
                ));
            }
            LightDesc::Spot {
                position,
                target,
                cone_half_angle_degrees: half,
                intensity: power,
                color,
                casts_shadows: true,
            }
        }
        Kind::Directional => LightDesc::Directional {
            direction: forward.to_array(),
            irradiance: power,
            color,
            shadow_center: [0.0; 3],
            shadow_extent: 1.0,
            casts_shadows: true,
        },
    };
    (f.errors.len() == errors).then_some(desc)
}
