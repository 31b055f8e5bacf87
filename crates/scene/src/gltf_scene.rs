//! A glTF file opened as a scene by itself (`epigraph render --scene room.glb`): the file's
//! meshes, camera and lights with default medium, shadow map and ambient.

use crate::load::parse;
use crate::scene::Scene;
use epigraph_source::{Error, Errors};
use std::path::Path;

/// The medium, shadow map and ambient a glTF file opened by itself gets: clear air
/// (Rayleigh at sea level, a light haze of Mie 0.02 per m with a forward Cornette-Shanks
/// lobe), a 1024-texel shadow map, and an ambient of 0.03.
pub const DEFAULTS: &str = "medium: (rayleigh: (0.0058, 0.0135, 0.0331), mie: 0.02, mie_phase: CornetteShanks(g: 0.76)),\n    shadow: (size: 1024),\n    ambient: 0.03,";

/// Whether `path` names a glTF file (`.gltf` or `.glb`, any case) rather than a scene file.
pub fn is_gltf(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("gltf") || e.eq_ignore_ascii_case("glb"))
}

/// The scene of the glTF file at `path` alone: its meshes, the first camera and every light
/// (at most [`crate::limits::MAX_LIGHTS`]) its nodes place, and [`DEFAULTS`]. A file without
/// a camera or a light is an error saying what to add.
pub fn load_gltf(path: &Path) -> Result<Scene, Errors> {
    let name = path
        .file_name()
        .and_then(|n| n.to_str())
        .ok_or_else(|| Errors(vec![Error::new(path, (1, 1), "not a file name")]))?;
    let reference = name.replace('\\', "\\\\").replace('"', "\\\"");
    let text = format!("(\n    gltf: (path: \"{reference}\"),\n    {DEFAULTS}\n)\n");
    parse(path, &text).map_err(|e| {
        Errors(
            e.0.into_iter()
                .map(|err| Error::new(path, (1, 1), plain(err.message)))
                .collect(),
        )
    })
}

/// Messages about the scene file no one wrote, said of the glTF file.
fn plain(message: String) -> String {
    for kind in ["camera", "light"] {
        if message.contains(&format!("gives no `{kind}`")) {
            let node = if kind == "camera" {
                "a node with a perspective camera"
            } else {
                "a node with a KHR_lights_punctual light"
            };
            return format!(
                "the glTF file places no {kind}: add {node}, or open it through a scene file that gives `{kind}` (gltf: (path: ...))"
            );
        }
    }
    message
}
