//! Reading text files, bounded: only regular files, at most [`MAX_FILE_BYTES`], so a FIFO or
//! a device never blocks a loader or fills memory. Relative paths missing on disk may be
//! served from a bundle of files compiled into the program.

use crate::error::Error;
use crate::location::Location;
use std::fs::{File, Metadata};
use std::io::{self, Read};
use std::path::{Component, Path};
use std::sync::OnceLock;

/// The largest file [`read_text`] reads: 4 MiB, far above any graph, scene or shader.
pub const MAX_FILE_BYTES: u64 = 4 << 20;

/// Files by repository-relative path (`graphs/frame.ron`, `shaders/tonemap.wgsl`) and text.
type Bundle = &'static [(&'static str, &'static str)];

static BUNDLE: OnceLock<Bundle> = OnceLock::new();

/// Registers files embedded in the program, keyed by repository-relative path with `/`
/// separators (`graphs/frame.ron`). [`read_text`] serves a relative path from them when
/// nothing exists at that path on disk, so a binary run outside the repository still finds
/// its shipped files, while files on disk (edited copies) win.
///
/// The first registration stays for the life of the process: returns true when `files` is
/// the registered bundle (also when registered again), false when another one was first.
pub fn set_bundle(files: &'static [(&'static str, &'static str)]) -> bool {
    std::ptr::eq(*BUNDLE.get_or_init(|| files), files)
}

/// Reads a text file, or a bundled file when a relative `path` does not exist on disk.
/// Errors are at `path:1:1`: a missing or unreadable file, a path that is not a regular file
/// (a directory, FIFO or device), a file over [`MAX_FILE_BYTES`], text that is not UTF-8.
pub fn read_text(path: &Path) -> Result<String, Error> {
    read_text_from(path, BUNDLE.get().copied().unwrap_or_default())
}

/// Whether [`read_text`] finds a file at `path`: a regular file on disk, or a bundled one
/// where nothing is on disk.
pub fn file_exists(path: &Path) -> bool {
    match std::fs::metadata(path) {
        Ok(meta) => meta.is_file(),
        Err(_) => bundled(BUNDLE.get().copied().unwrap_or_default(), path).is_some(),
    }
}

/// The relative paths of the registered bundle's files, in the bundle's order.
pub fn bundled_paths() -> Vec<&'static str> {
    let bundle = BUNDLE.get().copied().unwrap_or_default();
    bundle.iter().map(|(name, _)| *name).collect()
}

fn read_text_from(path: &Path, bundle: &[(&str, &'static str)]) -> Result<String, Error> {
    match std::fs::metadata(path) {
        Ok(meta) => read_regular(path, &meta),
        // A program without a file system (the web) reads the bundle alone.
        Err(e)
            if matches!(
                e.kind(),
                io::ErrorKind::NotFound | io::ErrorKind::Unsupported
            ) =>
        {
            match bundled(bundle, path) {
                Some(text) => Ok(text.to_owned()),
                None => Err(cannot_read(path, &e)),
            }
        }
        Err(e) => Err(cannot_read(path, &e)),
    }
}

/// Checks the kind and size before opening: opening a FIFO would wait for a writer.
fn read_regular(path: &Path, meta: &Metadata) -> Result<String, Error> {
    if !meta.is_file() {
        return Err(cannot_read(path, "it is not a regular file"));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(too_large(path));
    }
    let file = File::open(path).map_err(|e| cannot_read(path, &e))?;
    read_capped(file, MAX_FILE_BYTES)
        .map_err(|e| cannot_read(path, &e))?
        .ok_or_else(|| too_large(path))
}

/// At most `limit` bytes of UTF-8 text; `None` when the reader holds more (a file that grew
/// after it was measured).
fn read_capped(reader: impl Read, limit: u64) -> io::Result<Option<String>> {
    let mut text = String::new();
    reader.take(limit + 1).read_to_string(&mut text)?;
    Ok((text.len() as u64 <= limit).then_some(text))
}

/// The bundled text of a relative path, `.` and `..` folded (`graphs/../shaders/a.wgsl`).
fn bundled(bundle: &[(&str, &'static str)], path: &Path) -> Option<&'static str> {
    if bundle.is_empty() || !path.is_relative() {
        return None;
    }
    let mut parts: Vec<&str> = Vec::new();
    for component in path.components() {
        match component {
            Component::Normal(part) => parts.push(part.to_str()?),
            Component::CurDir => {}
            Component::ParentDir => {
                parts.pop()?;
            }
            Component::RootDir | Component::Prefix(_) => return None,
        }
    }
    let key = parts.join("/");
    bundle
        .iter()
        .find(|(name, _)| *name == key)
        .map(|(_, text)| *text)
}

fn cannot_read(path: &Path, why: impl std::fmt::Display) -> Error {
    Error::at(
        &Location::file_start(path),
        format!("cannot read the file: {why}"),
    )
}

fn too_large(path: &Path) -> Error {
    let mib = MAX_FILE_BYTES >> 20;
    cannot_read(path, format!("it is larger than the {mib} MiB limit"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    /// A fresh scratch directory for one test.
    fn scratch(test: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("epigraph-read-{}-{test}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("scratch directory");
        dir
    }

    const SHIPPED: &[(&str, &str)] = &[
        ("graphs/frame.ron", "(version: 1)"),
        ("shaders/tonemap.wgsl", "// tonemap"),
    ];

    #[test]
    fn files_up_to_the_limit_are_read_and_larger_ones_refused() {
        let dir = scratch("limit");
        let small = dir.join("small.ron");
        std::fs::write(&small, "(version: 1)").expect("write");
        assert_eq!(read_text(&small).expect("small"), "(version: 1)");
        let big = dir.join("big.ron");
        let file = File::create(&big).expect("create");
        file.set_len(MAX_FILE_BYTES + 1).expect("grow");
        let e = read_text(&big).expect_err("over the limit");
        assert_eq!(e.location, Location::file_start(&big));
        assert!(
            e.to_string()
                .ends_with("big.ron:1:1: cannot read the file: it is larger than the 4 MiB limit"),
            "{e}"
        );
        std::fs::remove_dir_all(&dir).expect("clean up");
    }

    #[test]
    fn an_endless_stream_stops_at_the_limit() {
        assert_eq!(read_capped(io::repeat(b'a'), 16).expect("read"), None);
        let exact = read_capped(&b"0123456789abcdef"[..], 16).expect("read");
        assert_eq!(exact.as_deref(), Some("0123456789abcdef"));
    }

    #[test]
    fn directories_and_fifos_are_not_regular_files() {
        let dir = scratch("kinds");
        let e = read_text(&dir).expect_err("a directory");
        assert_eq!(e.message, "cannot read the file: it is not a regular file");
        let fifo = dir.join("pipe.ron");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        assert!(made.expect("mkfifo runs").success(), "mkfifo failed");
        // Returns at once: a FIFO is refused before it is opened.
        let e = read_text(&fifo).expect_err("a FIFO");
        assert_eq!(e.message, "cannot read the file: it is not a regular file");
        assert_eq!(e.location, Location::file_start(&fifo));
        std::fs::remove_dir_all(&dir).expect("clean up");
    }

    #[cfg(unix)]
    #[test]
    fn a_device_is_not_read() {
        let e = read_text(Path::new("/dev/zero")).expect_err("a device");
        assert_eq!(e.message, "cannot read the file: it is not a regular file");
    }

    #[test]
    fn missing_relative_paths_fall_back_to_the_bundle() {
        let read = |p: &str| read_text_from(Path::new(p), SHIPPED);
        assert_eq!(read("graphs/frame.ron").expect("bundled"), "(version: 1)");
        let folded = read("./graphs/../shaders/tonemap.wgsl").expect("bundled");
        assert_eq!(folded, "// tonemap");
        let e = read("graphs/missing.ron").expect_err("not bundled");
        assert!(e.message.starts_with("cannot read the file: "), "{e}");
        assert!(read("../graphs/frame.ron").is_err());
        assert!(read_text_from(Path::new("/graphs/frame.ron"), SHIPPED).is_err());
    }

    #[test]
    fn files_on_disk_win_over_the_bundle() {
        // Tests run in the crate's directory, where `Cargo.toml` exists.
        let bundle: &[(&str, &str)] = &[("Cargo.toml", "bundled")];
        let text = read_text_from(Path::new("Cargo.toml"), bundle).expect("on disk");
        assert!(text.starts_with("[package]"), "{text}");
    }

    #[test]
    fn the_registered_bundle_serves_read_text() {
        const REGISTERED: &[(&str, &str)] = &[("epigraph-source-test/only-bundled.ron", "()")];
        assert!(set_bundle(REGISTERED));
        assert!(set_bundle(REGISTERED), "registering the same files again");
        assert!(!set_bundle(SHIPPED), "the first bundle stays");
        let text = read_text(Path::new("epigraph-source-test/only-bundled.ron"));
        assert_eq!(text.expect("bundled"), "()");
        assert!(file_exists(Path::new(
            "epigraph-source-test/only-bundled.ron"
        )));
        assert!(file_exists(Path::new("Cargo.toml")), "on disk");
        assert!(!file_exists(Path::new("src")), "a directory is no file");
        assert!(!file_exists(Path::new("epigraph-source-test/absent.ron")));
        assert_eq!(bundled_paths(), ["epigraph-source-test/only-bundled.ron"]);
    }
}
