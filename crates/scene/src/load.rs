//! Reading a scene file: RON syntax errors and semantic errors both carry file:line:column.

use crate::file::SceneFile;
use crate::scene::Scene;
use crate::validate::validate;
use epigraph_source::{parse_ron, read_text, Errors, SourceMap};
use std::path::Path;

/// Reads, parses and validates the scene file at `path`; a glTF file (`.gltf`, `.glb`) is
/// read as a scene by itself ([`crate::gltf_scene::load_gltf`]).
pub fn load(path: &Path) -> Result<Scene, Errors> {
    if crate::gltf_scene::is_gltf(path) {
        return crate::gltf_scene::load_gltf(path);
    }
    let src = read_text(path)?;
    parse(path, &src)
}

/// Parses and validates scene text; `path` is only used in error positions.
pub fn parse(path: &Path, src: &str) -> Result<Scene, Errors> {
    let file: SceneFile = parse_ron(path, src)?;
    validate(path, &SourceMap::build(src), &file)
}
