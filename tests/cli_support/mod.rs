//! What the render and bench command tests share: running the binary, its text output and a
//! scratch directory per test.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `epigraph` with `args` from the repository root.
#[allow(dead_code)] // not every test binary runs from the root
pub fn epigraph(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_epigraph"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs")
}

/// Output bytes as text.
pub fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// A fresh directory under the target dir for one test's files.
#[allow(dead_code)] // not every test binary writes files
pub fn scratch(test: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(test);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch dir");
    dir
}
