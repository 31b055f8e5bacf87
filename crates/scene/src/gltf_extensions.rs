//! The glTF extensions a file may use or require, and the schema check the gltf crate would
//! run, minus its refusal of required extensions it does not know: those are sorted here
//! instead into the ones read, the ones safely ignored (they refine shading epigraph does
//! not model) and the ones refused (they change the geometry or hide the images, so drawing
//! without them would draw something else).

use crate::gltf_load::InFile;
use epigraph_source::Error;
use gltf::json::validation::Validate;
use gltf::Document;

/// What the importer does with an extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Handling {
    /// Read and drawn as the extension says.
    Read,
    /// Accepted and left out of the drawing: the reason, for the note.
    Ignored(&'static str),
    /// Refused when required: the reason, for the error.
    Refused(&'static str),
}

const SHADING: &str = "epigraph shades diffuse surfaces only";

/// How `name` is handled; an extension this table does not know is refused.
pub fn handling(name: &str) -> Handling {
    match name {
        "KHR_lights_punctual"
        | "KHR_mesh_quantization"
        | "KHR_texture_transform"
        | "KHR_materials_emissive_strength" => Handling::Read,
        "KHR_materials_ior"
        | "KHR_materials_specular"
        | "KHR_materials_clearcoat"
        | "KHR_materials_sheen"
        | "KHR_materials_iridescence"
        | "KHR_materials_anisotropy"
        | "KHR_materials_dispersion"
        | "KHR_materials_unlit" => Handling::Ignored(SHADING),
        "KHR_materials_transmission"
        | "KHR_materials_volume"
        | "KHR_materials_diffuse_transmission" => Handling::Ignored(
            "epigraph shades diffuse surfaces only: transmissive ones are drawn opaque",
        ),
        "KHR_materials_variants" => {
            Handling::Ignored("the primitives' default materials are drawn")
        }
        "KHR_animation_pointer" => Handling::Ignored("epigraph draws the file at rest"),
        "KHR_xmp_json_ld" | "KHR_xmp" => Handling::Ignored("metadata only"),
        "KHR_materials_pbrSpecularGlossiness" => {
            Handling::Refused("its base colour lies in the extension, not in pbrMetallicRoughness")
        }
        "KHR_texture_basisu" | "EXT_texture_webp" | "EXT_texture_avif" | "MSFT_texture_dds" => {
            Handling::Refused(
                "its images are in a format epigraph does not decode (PNG and JPEG only)",
            )
        }
        "KHR_draco_mesh_compression" | "EXT_meshopt_compression" => {
            Handling::Refused("the geometry is compressed and epigraph does not decompress it")
        }
        "EXT_mesh_gpu_instancing" => {
            Handling::Refused("it places meshes that epigraph would not draw")
        }
        _ => Handling::Refused("epigraph does not know it"),
    }
}

/// Runs the glTF schema and index checks, and sorts the extensions the file uses and
/// requires: a required extension that is refused is an error naming it; each ignored one
/// (used or required) gives one note.
pub(crate) fn check(f: &mut InFile, doc: &Document) -> Vec<String> {
    let root = doc.as_json();
    root.validate(root, gltf::json::Path::new, &mut |path, error| {
        let path = path();
        let unknown_required = path.as_str().starts_with("extensionsRequired")
            && error == gltf::json::validation::Error::Unsupported;
        if !unknown_required {
            f.errors
                .push(Error::new(f.file, (1, 1), format!("{path}: {error}")));
        }
    });
    for (i, name) in root.extensions_required.iter().enumerate() {
        if let Handling::Refused(why) = handling(name) {
            f.fail(format!(
                "extensionsRequired[{i}]: the file requires {name}, which is not supported: {why}"
            ));
        }
    }
    let mut notes = Vec::new();
    let mut seen = Vec::new();
    for name in root.extensions_required.iter().chain(&root.extensions_used) {
        if seen.contains(name) {
            continue;
        }
        seen.push(name.clone());
        if let Handling::Ignored(why) = handling(name) {
            notes.push(format!(
                "{}: glTF extension {name} ignored ({why})",
                f.file.display()
            ));
        }
    }
    notes
}
