//! The scene corpus: real-content scenes (rooms, halls, louvres, foliage, a desk) built in
//! code and written as glTF 2.0 files (`graphs/scenes/corpus/<name>.gltf`, buffers and
//! textures as data URIs) with a scene file each (`graphs/scenes/<name>.ron`) that adds the
//! medium, shadow-map size and ambient. Deterministic: [`files`] gives the same bytes on every
//! run, and a test holds the committed files to them.
//!
//! Regenerate with `cargo run -p epigraph-corpus` (writes under `graphs/scenes`), or check the
//! committed files with `cargo run -p epigraph-corpus -- --check`.

pub mod document;
pub mod geometry;
pub mod parts;
pub mod scene_file;
pub mod scenes;
pub mod texture;

use std::path::{Path, PathBuf};

pub use scenes::{all, CorpusScene};

/// Why the corpus could not be written or checked.
#[derive(Debug, thiserror::Error)]
pub enum CorpusError {
    /// The output directory is missing or not a directory.
    #[error("{}: not a directory (the corpus is written into an existing scene directory)", .0.display())]
    NotADirectory(PathBuf),
    /// Reading or writing a file failed.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// What failed.
        source: std::io::Error,
    },
    /// A texture could not be encoded.
    #[error("{scene}: texture: {message}")]
    Texture {
        /// The scene.
        scene: &'static str,
        /// The encoder's message.
        message: String,
    },
}

/// Folder of the glTF files, relative to the scene directory.
pub const GLTF_DIR: &str = "corpus";

/// Every file of the corpus as (path relative to the scene directory, contents): each
/// scene's `corpus/<name>.gltf` and `<name>.ron`, in [`all`]'s order.
pub fn files() -> Result<Vec<(PathBuf, String)>, CorpusError> {
    let mut out = Vec::new();
    for scene in all()? {
        let name = scene.document.name;
        out.push((
            Path::new(GLTF_DIR).join(format!("{name}.gltf")),
            scene.document.to_gltf(),
        ));
        out.push((
            PathBuf::from(format!("{name}.ron")),
            scene.scene_file_text(),
        ));
    }
    Ok(out)
}

fn check_dir(dir: &Path) -> Result<(), CorpusError> {
    if dir.is_dir() {
        Ok(())
    } else {
        Err(CorpusError::NotADirectory(dir.to_path_buf()))
    }
}

/// Writes every corpus file below the scene directory `dir` (creating `dir/corpus`),
/// returning the paths written; `dir` itself must exist.
pub fn write(dir: &Path) -> Result<Vec<PathBuf>, CorpusError> {
    check_dir(dir)?;
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source| CorpusError::Io { path, source }
    };
    let gltf_dir = dir.join(GLTF_DIR);
    std::fs::create_dir_all(&gltf_dir).map_err(io(&gltf_dir))?;
    let mut written = Vec::new();
    for (relative, text) in files()? {
        let path = dir.join(relative);
        std::fs::write(&path, text).map_err(io(&path))?;
        written.push(path);
    }
    Ok(written)
}

/// The corpus files below `dir` that are missing or differ from what [`write`] would write.
pub fn stale(dir: &Path) -> Result<Vec<PathBuf>, CorpusError> {
    check_dir(dir)?;
    let mut out = Vec::new();
    for (relative, text) in files()? {
        let path = dir.join(relative);
        if std::fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
            out.push(path);
        }
    }
    Ok(out)
}
