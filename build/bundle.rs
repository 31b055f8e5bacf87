//! Writes the bundle of shipped files (graphs, scenes, profiles, shaders) as Rust source that
//! embeds each with `include_str!`: used by the command line's and the web page's build
//! scripts, so that both carry the same files.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The folders whose files travel inside the program, relative to the repository root.
const EMBEDDED_DIRS: &[&str] = &["graphs", "shaders"];

/// Writes `bundle.rs` (a `BUNDLE` of repository-relative path and text) into `OUT_DIR`, with
/// the files below `root`'s embedded folders, and asks cargo to rerun when they change.
pub fn write_bundle(root: &Path) {
    let mut files = Vec::new();
    for dir in EMBEDDED_DIRS {
        println!("cargo:rerun-if-changed={}", root.join(dir).display());
        collect(root, &root.join(dir), &mut files);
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
