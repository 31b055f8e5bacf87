//! What the render and bench command tests share: running the binary, its text output and a
//! scratch directory per test.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

/// `render` at 32x18 on the lavapipe profile, the smallest render the tests run; `--out`
/// and the rest follow.
#[allow(dead_code)] // not every test binary renders
pub const TINY_RENDER: [&str; 5] = ["render", "--profile", "lavapipe", "--size", "32x18"];

/// Runs `epigraph` with `args` from the repository root.
#[allow(dead_code)] // not every test binary runs from the root
pub fn epigraph(args: &[&str]) -> Output {
    epigraph_in_env(args, &[], &[])
}

/// Runs `epigraph` like [`epigraph`], with the variables of `set` set and those of `unset`
/// removed.
pub fn epigraph_in_env(args: &[&str], set: &[(&str, &str)], unset: &[&str]) -> Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_epigraph"));
    command
        .args(args)
        .envs(set.iter().copied())
        .current_dir(env!("CARGO_MANIFEST_DIR"));
    for name in unset {
        command.env_remove(name);
    }
    command.output().expect("runs")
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

/// Starts `epigraph` with `args` from the repository root, both outputs piped.
#[allow(dead_code)] // not every test binary needs the process itself
pub fn spawn(args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_epigraph"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("runs")
}

/// Runs `epigraph` with `args` from the repository root; `None` when it was still running
/// after `deadline` and had to be killed (a hang).
#[allow(dead_code)] // not every test binary guards against hangs
pub fn run_bounded(args: &[&str], deadline: Duration) -> Option<Output> {
    let mut child = spawn(args);
    let start = Instant::now();
    while child.try_wait().expect("waits").is_none() {
        if start.elapsed() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    Some(child.wait_with_output().expect("output"))
}

/// `file:line:column` of `needle` on the first line of `file` that holds `on_line` (1-based),
/// so tests name positions without hard-coding line numbers.
#[allow(dead_code)]
pub fn position(file: &str, on_line: &str, needle: &str) -> String {
    let source = std::fs::read_to_string(file).unwrap();
    let (i, line) = source
        .lines()
        .enumerate()
        .find(|(_, l)| l.contains(on_line))
        .unwrap_or_else(|| panic!("no line with {on_line} in {file}"));
    let column = line
        .find(needle)
        .unwrap_or_else(|| panic!("no {needle} on line {} of {file}", i + 1))
        + 1;
    format!("{file}:{}:{column}", i + 1)
}
