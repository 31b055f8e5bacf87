//! What the viewer tests share: the viewer run in a window (under Xvfb when there is no
//! display), a scratch copy of the graphs and shaders to edit, images and their PSNR.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// The size every viewer test renders at: seconds on lavapipe.
pub const SIZE: &str = "160x90";

/// Longest a viewer run may take before the test calls it a hang.
const DEADLINE: Duration = Duration::from_secs(300);

/// A fresh directory under the target dir holding copies of `graphs/` and `shaders/`.
pub fn copied_root(test: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(test);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch dir");
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    for sub in ["graphs", "shaders"] {
        copy_dir(&repo.join(sub), &dir.join(sub));
    }
    dir
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("mkdir");
    for entry in std::fs::read_dir(from).expect("read dir") {
        let entry = entry.expect("entry");
        let target = to.join(entry.file_name());
        if entry.file_type().expect("type").is_dir() {
            copy_dir(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), &target).expect("copy");
        }
    }
}

/// A command running `epigraph` in `dir`: directly where a display is set, else through
/// `xvfb-run -a`; a machine with neither fails the test, saying what to install.
fn epigraph_in_window(dir: &Path) -> Command {
    let binary = env!("CARGO_BIN_EXE_epigraph");
    let mut command = if std::env::var_os("DISPLAY").is_some() {
        Command::new(binary)
    } else {
        let found = Command::new("xvfb-run")
            .arg("--help")
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok();
        assert!(
            found,
            "the viewer tests need a display: DISPLAY is unset and xvfb-run is missing \
             (apt-get install xvfb)"
        );
        let mut c = Command::new("xvfb-run");
        c.args(["-a", binary]);
        c
    };
    command.current_dir(dir);
    command
}

/// One viewer at a time in a test binary: `xvfb-run -a` picks a free display number, and
/// two started at once can pick the same one.
static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

/// Runs `epigraph ARGS` in `dir` (in a window), killed after a deadline.
pub fn run_in(dir: &Path, args: &[&str]) -> Output {
    // A test that failed while holding the lock leaves it poisoned, not unusable.
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let mut child = epigraph_in_window(dir)
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starts");
    let start = Instant::now();
    while child.try_wait().expect("waits").is_none() {
        if start.elapsed() > DEADLINE {
            let _ = child.kill();
            panic!("epigraph {args:?} still ran after {DEADLINE:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().expect("output")
}

/// `command` on the copied root's graph, shaders and profiles with the lavapipe profile at
/// `size`, then `extra`.
pub fn on_copy(dir: &Path, command: &str, size: &str, extra: &[&str]) -> Output {
    let mut args = vec![
        command,
        "--graph",
        "graphs/frame.ron",
        "--shaders",
        "shaders",
        "--profiles",
        "graphs/profiles.ron",
        "--profile",
        "lavapipe",
        "--size",
        size,
    ];
    args.extend_from_slice(extra);
    run_in(dir, &args)
}

/// `view` on the copied root's files at [`SIZE`] with the lavapipe profile, then `extra`.
pub fn view(dir: &Path, extra: &[&str]) -> Output {
    on_copy(dir, "view", SIZE, extra)
}

/// `render` of `scene` on the copied root's files at [`SIZE`] with the lavapipe profile to
/// `out`, which must succeed.
#[allow(dead_code)] // the error tests render nothing
pub fn render(dir: &Path, scene: &str, out: &str) {
    render_at(dir, scene, SIZE, out);
}

/// [`render`] at `size`.
#[allow(dead_code)] // the error tests render nothing
pub fn render_at(dir: &Path, scene: &str, size: &str, out: &str) {
    assert_success(&on_copy(
        dir,
        "render",
        size,
        &["--scene", scene, "--out", out],
    ));
}

/// stderr as text.
pub fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// Panics with the run's output unless it succeeded.
#[allow(dead_code)] // the error tests expect failures
pub fn assert_success(output: &Output) {
    assert!(
        output.status.success(),
        "exit {:?}\nstdout:\n{}\nstderr:\n{}",
        output.status,
        String::from_utf8_lossy(&output.stdout),
        stderr(output)
    );
}

/// RGB bytes and size of a PNG.
#[allow(dead_code)] // not every test binary checks images
pub fn rgb(path: &Path) -> (u32, u32, Vec<u8>) {
    let image = image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgb8();
    (image.width(), image.height(), image.into_raw())
}

/// Peak signal-to-noise ratio of two 8-bit images in dB (infinite when equal).
#[allow(dead_code)] // not every test binary checks images
pub fn psnr(a: &[u8], b: &[u8]) -> f64 {
    assert_eq!(a.len(), b.len(), "images of different sizes");
    let squared: f64 = a
        .iter()
        .zip(b)
        .map(|(x, y)| (f64::from(*x) - f64::from(*y)).powi(2))
        .sum();
    let mse = squared / a.len() as f64;
    if mse == 0.0 {
        f64::INFINITY
    } else {
        10.0 * (255.0f64 * 255.0 / mse).log10()
    }
}

/// `file:line:column` of the character just after `text` in `path` (1-based), the way the
/// file reads after an edit; `shown` is how the message names the file.
#[allow(dead_code)] // not every test binary checks positions
pub fn position_after(path: &Path, text: &str, shown: &str) -> String {
    let source = std::fs::read_to_string(path).expect("reads");
    let (i, line) = source
        .lines()
        .enumerate()
        .find(|(_, l)| l.contains(text))
        .unwrap_or_else(|| panic!("no {text:?} in {}", path.display()));
    let column = line.find(text).expect("on the line") + text.len() + 1;
    format!("{shown}:{}:{column}", i + 1)
}

/// Writes a script file into `dir`.
pub fn script(dir: &Path, text: &str) -> PathBuf {
    let path = dir.join("script.ron");
    std::fs::write(&path, text).expect("script");
    path
}
