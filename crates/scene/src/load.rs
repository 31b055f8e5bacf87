//! Reading a scene file: RON syntax errors and semantic errors both carry file:line:column.

use crate::file::SceneFile;
use crate::scene::Scene;
use crate::validate::validate;
use epigraph_graph::error::Errors;
use epigraph_graph::source::{parse_ron, read_source, SourceMap};
use std::path::Path;

/// Reads, parses and validates the scene file at `path`.
pub fn load(path: &Path) -> Result<Scene, Errors> {
    let src = read_source(path).map_err(|e| Errors(vec![e]))?;
    parse(path, &src)
}

/// Parses and validates scene text; `path` is only used in error positions.
pub fn parse(path: &Path, src: &str) -> Result<Scene, Errors> {
    let file: SceneFile = parse_ron(path, src).map_err(|e| Errors(vec![e]))?;
    validate(path, &SourceMap::build(src), &file)
}
