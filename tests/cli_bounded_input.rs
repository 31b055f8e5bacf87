//! Graph, scene and profile files are read only when they are regular files under the size
//! cap: a device that never ends, a FIFO nobody writes, a directory and an oversized file are
//! each an error at `path:1:1`, at once, with exit 1.

mod cli_support;

use cli_support::{run_bounded, scratch, text};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

/// Far beyond what a refused file takes; a read of `/dev/zero` or a FIFO would never end.
const DEADLINE: Duration = Duration::from_secs(60);

fn run(args: &[&str]) -> (Option<i32>, String) {
    let out = run_bounded(args, DEADLINE)
        .unwrap_or_else(|| panic!("{args:?} still running after {DEADLINE:?}"));
    (out.status.code(), text(&out.stderr))
}

/// The special files: a FIFO, a directory and a file one byte over the 4 MiB cap.
fn hostile_files() -> (PathBuf, PathBuf, PathBuf) {
    let dir = scratch("cli_bounded_input");
    let fifo = dir.join("scene.fifo");
    let made = Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .expect("mkfifo runs");
    assert!(made.success(), "mkfifo failed");
    let folder = dir.join("folder.ron");
    std::fs::create_dir_all(&folder).expect("folder");
    let big = dir.join("big.ron");
    let file = std::fs::File::create(&big).expect("big file");
    file.set_len(4 * 1024 * 1024 + 1).expect("sparse length");
    (fifo, folder, big)
}

fn assert_refused(flag: &str, path: &Path, why: &str) {
    let path_text = path.to_str().expect("UTF-8");
    let (code, stderr) = run(&["render", flag, path_text, "--size", "16x9"]);
    assert_eq!(code, Some(1), "{flag} {path_text}: {stderr}");
    let expected = format!("{path_text}:1:1: cannot read the file: {why}");
    assert!(
        stderr.contains(&expected),
        "{flag}: expected `{expected}` in:\n{stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
}

#[test]
fn endless_devices_fifos_folders_and_huge_files_are_refused_at_once() {
    let (fifo, folder, big) = hostile_files();
    let not_regular = "it is not a regular file";
    let too_large = "it is larger than the 4 MiB limit";
    assert_refused("--scene", Path::new("/dev/zero"), not_regular);
    assert_refused("--scene", &fifo, not_regular);
    assert_refused("--scene", &folder, not_regular);
    assert_refused("--scene", &big, too_large);
    assert_refused("--graph", &fifo, not_regular);
    assert_refused("--graph", &big, too_large);
    let (code, stderr) = run(&[
        "render",
        "--profile",
        "lavapipe",
        "--profiles",
        "/dev/zero",
        "--size",
        "16x9",
    ]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.contains("/dev/zero:1:1: cannot read the file: it is not a regular file"),
        "{stderr}"
    );
}
