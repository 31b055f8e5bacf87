//! The binary carries its graphs, scenes, profiles and shaders: a copy of it, run in an empty
//! directory outside the repository, renders the default scene, and the image is the one the
//! checkout's files give.

mod cli_support;

use cli_support::{epigraph, text};
use std::io::ErrorKind;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::Duration;

/// A fresh empty directory outside the repository.
fn empty_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("epigraph-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temporary directory");
    dir
}

/// Runs a freshly copied binary. A test thread that forks while another copies a file hands
/// the child the copy's write handle for a moment, and exec refuses a file open for writing
/// ("Text file busy"): retry until that handle is closed.
fn run(command: &mut Command) -> Output {
    for _ in 0..50 {
        match command.output() {
            Err(e) if e.kind() == ErrorKind::ExecutableFileBusy => {
                std::thread::sleep(Duration::from_millis(100));
            }
            other => return other.expect("runs"),
        }
    }
    panic!("the copied binary stayed busy for 5 s");
}

fn png_pixels(path: &Path) -> (u32, u32, Vec<u8>) {
    let image = image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgba8();
    (image.width(), image.height(), image.into_raw())
}

#[test]
fn an_installed_copy_renders_the_default_scene_from_an_empty_directory() {
    let home = empty_dir("install");
    let installed = home.join("bin/epigraph");
    std::fs::create_dir_all(installed.parent().expect("bin")).expect("bin dir");
    std::fs::copy(env!("CARGO_BIN_EXE_epigraph"), &installed).expect("copy the binary");
    let work = home.join("work");
    std::fs::create_dir_all(&work).expect("work dir");

    let args = ["render", "--size", "32x18", "--profile", "lavapipe"];
    let out = run(Command::new(&installed).args(args).current_dir(&work));
    assert!(out.status.success(), "{}", text(&out.stderr));
    let anywhere = work.join("out/render.png");
    assert!(anywhere.is_file(), "no {}", anywhere.display());

    // The same render from the checkout, whose files are read from disk.
    let here = home.join("checkout.png");
    let here_arg = here.to_str().expect("UTF-8 path");
    let out = epigraph(&[&args[..], &["--out", here_arg]].concat());
    assert!(out.status.success(), "{}", text(&out.stderr));

    let (w, h, embedded) = png_pixels(&anywhere);
    assert_eq!((w, h), (32, 18));
    let (_, _, on_disk) = png_pixels(&here);
    assert_eq!(embedded, on_disk, "the embedded files render another image");
    assert!(embedded.chunks(4).any(|p| p[0] > 16), "the render is black");

    // bench finds the shipped scenes by name, and lists them, without a folder on disk.
    let bench = |scenes: &str| {
        run(Command::new(&installed)
            .args([
                "bench",
                "--scenes",
                scenes,
                "--variants",
                "brute_force,epipolar",
            ])
            .args(["--profiles", "lavapipe", "--size", "16x9", "--frames", "1"])
            .args(["--out", "bench"])
            .current_dir(&work))
    };
    let out = bench("spot_colonnade");
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(work.join("bench/results.csv").is_file());
    let out = bench("nowhere");
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("expected one of: atrium, eight_lights, foliage_screen, great_hall"),
        "{stderr}"
    );
    let _ = std::fs::remove_dir_all(&home);
}

#[test]
fn a_file_named_on_the_command_line_is_read_from_the_current_directory() {
    let work = empty_dir("relative");
    let installed = work.join("epigraph");
    std::fs::copy(env!("CARGO_BIN_EXE_epigraph"), &installed).expect("copy the binary");
    // A shipped name that is not in this directory: the embedded copy would answer, so a
    // broken local file of that name must be the one read.
    std::fs::create_dir_all(work.join("graphs/scenes")).expect("scene dir");
    std::fs::write(
        work.join("graphs/scenes/spot_colonnade.ron"),
        "(camera: oops)",
    )
    .expect("scene");
    let out = run(Command::new(&installed)
        .args(["render", "--size", "32x18", "--profile", "lavapipe"])
        .current_dir(&work));
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stdout));
    let stderr = text(&out.stderr);
    assert!(
        stderr.starts_with("graphs/scenes/spot_colonnade.ron:1:"),
        "{stderr}"
    );
    let _ = std::fs::remove_dir_all(&work);
}
