//! Output files: checked before any input is read or GPU work starts, then written to a
//! temporary file beside the target and renamed over it, so a failure never leaves a
//! truncated or half-written file where a good one was.

use std::path::Path;

/// What a file holds; its extension must say so, since the writers pick the format by it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// 8-bit sRGB PNG.
    Png,
    /// Linear 32-bit float EXR.
    Exr,
    /// Graphviz DOT text.
    Dot,
    /// glTF 2.0 JSON.
    Gltf,
}

impl Kind {
    /// The extensions accepted, the first one named in messages.
    fn extensions(self) -> &'static [&'static str] {
        match self {
            Kind::Png => &["png"],
            Kind::Exr => &["exr"],
            Kind::Dot => &["dot", "gv"],
            Kind::Gltf => &["gltf"],
        }
    }
}

/// An error unless `path` ends in `kind`'s extension, is not a directory and its directory
/// exists or can be made; `flag` names the argument in the message.
pub fn check_output(flag: &str, path: &Path, kind: Kind) -> Result<(), String> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    let wanted = kind.extensions();
    if !ext.as_deref().is_some_and(|e| wanted.contains(&e)) {
        let list = wanted
            .iter()
            .map(|e| format!(".{e}"))
            .collect::<Vec<_>>()
            .join(" or ");
        return Err(format!(
            "{flag} {}: expected a file name ending in {list}",
            path.display()
        ));
    }
    if path.is_dir() {
        return Err(format!("{flag} {}: is a directory", path.display()));
    }
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => check_dir(flag, dir),
        _ => Ok(()),
    }
}

/// Makes `dir` (and its parents) unless it exists; an error names `flag` when it cannot.
pub fn check_dir(flag: &str, dir: &Path) -> Result<(), String> {
    if dir.exists() && !dir.is_dir() {
        return Err(format!("{flag} {}: is not a directory", dir.display()));
    }
    std::fs::create_dir_all(dir)
        .map_err(|e| format!("{flag} {}: cannot create the directory: {e}", dir.display()))
}

pub use epigraph_source::write_atomically;

/// Writes `bytes` to `path` through [`write_atomically`].
pub fn write_file(path: &Path, bytes: impl AsRef<[u8]>) -> Result<(), String> {
    write_atomically(path, |tmp| {
        std::fs::write(tmp, bytes).map_err(|e| format!("{}: cannot write: {e}", path.display()))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    fn dir(test: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("epigraph-output-{test}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn a_wrong_extension_names_the_flag_and_the_expected_one() {
        assert_eq!(
            check_output("--out", Path::new("keep.jpg"), Kind::Png).unwrap_err(),
            "--out keep.jpg: expected a file name ending in .png"
        );
        assert_eq!(
            check_output("-o", Path::new("plan"), Kind::Dot).unwrap_err(),
            "-o plan: expected a file name ending in .dot or .gv"
        );
        assert!(check_output("--exr", Path::new("a.EXR"), Kind::Exr).is_ok());
    }

    #[test]
    fn a_failed_write_leaves_the_old_file_and_no_temporary() {
        let dir = dir("failed");
        let path = dir.join("keep.png");
        std::fs::write(&path, b"old").unwrap();
        let err = write_atomically(&path, |tmp| {
            std::fs::write(tmp, b"half").unwrap();
            Err("encoder failed".to_owned())
        });
        assert_eq!(err.unwrap_err(), "encoder failed");
        assert_eq!(std::fs::read(&path).unwrap(), b"old");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        write_file(&path, b"new").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
    }
}
