//! Which lights a scene file gives, `light`, `lights` or its glTF file's, and where each was
//! written, so that every check of a light points at that light.

use crate::checker::Checker;
use crate::file::{LightDesc, SceneFile};
use crate::gltf_lights::GltfLight;
use crate::gltf_load::fit_shadow_box;
use crate::limits::MAX_LIGHTS;
use crate::mesh::MeshSet;
use epigraph_source::PathSeg;

/// One light as the file gives it.
pub(crate) struct LightSource {
    /// The light; a glTF directional light's shadow box already fitted to the meshes.
    pub desc: LightDesc,
    /// Where it was written: `light`, `lights[2]`, or `gltf["light 1 `lamp`"]` (positioned at
    /// the scene's `gltf` field, naming the glTF light).
    pub at: Vec<PathSeg>,
}

/// Whether the scene file gives no light of its own, so that its glTF file's are wanted.
pub(crate) fn wants_gltf_lights(file: &SceneFile) -> bool {
    file.light.is_none() && file.lights.is_empty()
}

/// The scene's lights, first first: the file's `light`, else its `lights` (at most
/// [`MAX_LIGHTS`]), else `gltf` (the glTF lights chosen on import). Empty, with an error
/// recorded, when the file gives both `light` and `lights` or no light at all.
pub(crate) fn light_sources(
    c: &mut Checker,
    file: &SceneFile,
    gltf: Vec<GltfLight>,
    meshes: &MeshSet,
) -> Vec<LightSource> {
    let field = |name: &str| vec![PathSeg::field(name)];
    match (&file.light, file.lights.as_slice()) {
        (Some(_), [_, ..]) => {
            c.field("lights", |c| {
                c.fail("give either `light` or `lights`, not both")
            });
            Vec::new()
        }
        (Some(d), []) => vec![LightSource {
            desc: d.clone(),
            at: field("light"),
        }],
        (None, list @ [_, ..]) => {
            if list.len() > MAX_LIGHTS {
                c.field("lights", |c| {
                    c.index(MAX_LIGHTS, |c| {
                        c.fail(format!(
                            "{} lights given, more than the {MAX_LIGHTS} a scene may have",
                            list.len()
                        ))
                    })
                });
            }
            let listed = list.iter().take(MAX_LIGHTS).enumerate();
            listed
                .map(|(i, d)| LightSource {
                    desc: d.clone(),
                    at: vec![PathSeg::field("lights"), PathSeg::Index(i)],
                })
                .collect()
        }
        (None, []) if gltf.is_empty() => {
            if file.gltf.is_none() {
                c.field("light", |c| {
                    c.fail("the scene has no light: give `light` or `lights`, or a `gltf` file with one")
                });
            }
            Vec::new()
        }
        (None, []) => gltf
            .into_iter()
            .filter_map(|l| from_gltf(c, l, meshes))
            .collect(),
    }
}

/// A glTF light at the scene's `gltf` field; a directional one's shadow box fits the meshes,
/// so without meshes it is an error.
fn from_gltf(c: &mut Checker, light: GltfLight, meshes: &MeshSet) -> Option<LightSource> {
    let at = vec![PathSeg::field("gltf"), PathSeg::key(&light.label())];
    let mut desc = light.desc;
    if matches!(desc, LightDesc::Directional { .. }) {
        let Some(bounds) = meshes.bounds() else {
            c.within(&at, |c| {
                c.fail("a directional glTF light's shadow box fits the meshes, and there are none; give the scene a `light`")
            });
            return None;
        };
        fit_shadow_box(&mut desc, bounds);
    }
    Some(LightSource { desc, at })
}
