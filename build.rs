//! Embeds the shipped graphs, scenes, profiles and shaders in the binary, so that `epigraph`
//! renders its default scene from any directory.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The folders whose files travel inside the binary, relative to the crate root.
const EMBEDDED_DIRS: &[&str] = &["graphs", "shaders"];

fn main() {
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets this"));
    let mut files = Vec::new();
    for dir in EMBEDDED_DIRS {
        println!("cargo:rerun-if-changed={dir}");
        collect(&root, &root.join(dir), &mut files);
    }
    files.sort();
    let mut out = String::from("/// Shipped files by repository-relative path.\n");
    out.push_str("pub static BUNDLE: &[(&str, &str)] = &[\n");
    for (relative, full) in &files {
        writeln!(out, "    ({relative:?}, include_str!({full:?})),").expect("write to a string");
    }
    out.push_str("];\n");
    let target =
        PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets this")).join("bundle.rs");
    std::fs::write(target, out).expect("OUT_DIR is writable");
}

/// Every file below `dir`, as (path relative to `root` with `/` separators, absolute path).
fn collect(root: &Path, dir: &Path, files: &mut Vec<(String, String)>) {
    let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    for entry in entries {
        let path = entry.expect("directory entry").path();
        if path.is_dir() {
            collect(root, &path, files);
        } else if matches!(
            path.extension().and_then(|e| e.to_str()),
            Some("ron" | "wgsl")
        ) {
            let relative = path.strip_prefix(root).expect("below the root");
            let relative = relative
                .components()
                .map(|c| c.as_os_str().to_string_lossy())
                .collect::<Vec<_>>()
                .join("/");
            files.push((relative, path.display().to_string()));
        }
    }
}
