//! Output files: a bad `--out`/`--exr` is refused before anything is read or rendered and an
//! existing file there keeps its bytes; a good render replaces the file whole; a frame with
//! NaN pixels is an error and writes nothing.

mod cli_support;

use cli_support::{epigraph, scratch, text, TINY_RENDER};
use std::path::Path;

const OLD: &[u8] = b"an older file that must survive";

/// `render` at 32x18 on lavapipe with `extra` arguments.
fn render(extra: &[&str]) -> std::process::Output {
    epigraph(&[&TINY_RENDER[..], extra].concat())
}

fn old_file(path: &Path) -> &str {
    std::fs::write(path, OLD).expect("write");
    path.to_str().unwrap()
}

#[test]
fn a_bad_out_or_exr_is_refused_and_the_existing_file_keeps_its_bytes() {
    let dir = scratch("outputs_bad");
    let good_png = dir.join("good.png");
    let cases = [
        ("--out", "existing.exr", ".png"),
        ("--out", "keep.jpg", ".png"),
        ("--exr", "existing.png", ".exr"),
    ];
    for (flag, name, expected) in cases {
        let path = dir.join(name);
        let out = match flag {
            "--out" => render(&["--out", old_file(&path)]),
            _ => render(&[
                "--out",
                good_png.to_str().unwrap(),
                "--exr",
                old_file(&path),
            ]),
        };
        assert_eq!(out.status.code(), Some(1), "{flag} {name}");
        let message = format!(
            "{flag} {}: expected a file name ending in {expected}\n",
            path.display()
        );
        assert_eq!(text(&out.stderr), message);
        assert_eq!(std::fs::read(&path).expect("still there"), OLD);
    }
    assert!(!good_png.exists());
}

#[test]
fn a_good_render_replaces_an_existing_file_and_leaves_no_temporary() {
    let dir = scratch("outputs_replace");
    let png = dir.join("r.png");
    let out = render(&["--out", old_file(&png)]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let image = image::open(&png).expect("a PNG").to_rgb8();
    assert_eq!(image.dimensions(), (32, 18));
    let names: Vec<_> = std::fs::read_dir(&dir)
        .expect("dir")
        .map(|e| e.expect("entry").file_name())
        .collect();
    assert_eq!(names, ["r.png"]);
}

#[test]
fn directory_outputs_that_are_files_are_refused_before_any_work() {
    let dir = scratch("outputs_dirs");
    let file = dir.join("results");
    for args in [
        vec!["bench", "--out", old_file(&file)],
        vec!["stability", "--out", old_file(&file)],
        vec![
            "debug-views",
            "--scene",
            "graphs/scenes/spot_colonnade.ron",
            "--out",
            old_file(&file),
        ],
    ] {
        let out = epigraph(&args);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let message = format!("--out {}: is not a directory\n", file.display());
        assert_eq!(text(&out.stderr), message);
        assert_eq!(std::fs::read(&file).expect("still there"), OLD);
    }
    let dot = dir.join("plan.txt");
    let out = epigraph(&["dot", "graphs/epipolar.ron", "-o", old_file(&dot)]);
    assert_eq!(out.status.code(), Some(1));
    let message = format!(
        "--output {}: expected a file name ending in .dot or .gv\n",
        dot.display()
    );
    assert_eq!(text(&out.stderr), message);
    assert_eq!(std::fs::read(&dot).expect("still there"), OLD);
}

/// The shipped graphs copied under `dir` with `refine_threshold`'s declared range taken out,
/// so that a negative threshold reaches the GPU and leaves NaN there; the host graph's path.
fn graphs_without_the_threshold_range(dir: &Path) -> String {
    let copy = dir.join("graphs");
    std::fs::create_dir_all(&copy).expect("graphs copy");
    let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("graphs");
    // Every graph file the frame may include as a subgraph.
    let names: Vec<String> = std::fs::read_dir(&shipped)
        .expect("graphs")
        .map(|e| {
            e.expect("graphs entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .filter(|n| n.ends_with(".ron"))
        .collect();
    for name in &names {
        let text = std::fs::read_to_string(shipped.join(name)).expect("shipped graph");
        let range = "\"refine_threshold\": (min: 0),";
        assert!(
            name != "epipolar.ron" || text.contains(range),
            "no range to remove"
        );
        std::fs::write(copy.join(name), text.replace(range, "")).expect("write the copy");
    }
    copy.join("frame.ron").to_str().unwrap().to_owned()
}

#[test]
fn a_frame_with_nan_pixels_is_an_error_and_writes_no_png() {
    let dir = scratch("outputs_nan");
    let graph = graphs_without_the_threshold_range(&scratch("outputs_nan_graphs"));
    let png = dir.join("nan.png");
    let out = render(&[
        "--graph",
        &graph,
        "--set",
        "refine_threshold=-1",
        "--out",
        png.to_str().unwrap(),
    ]);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    // A negative refinement threshold leaves NaN wherever a sample is refined; the unwarp
    // pass is the first whose output still holds it.
    assert_eq!(
        stderr,
        "scattering result `scattered_epipolar`: 502 of 576 pixels NaN or infinite, 0 unfilled; \
         the first pass whose written texture (of those not since overwritten) holds one: \
         `scatter/unwarp` (`scattered_epipolar`)\n"
    );
    assert!(!png.exists());
    assert_eq!(std::fs::read_dir(&dir).expect("dir").count(), 0);
}

#[test]
fn bench_and_debug_views_refuse_a_frame_with_nan_pixels_and_write_nothing() {
    let dir = scratch("outputs_nan_bench");
    let graph = graphs_without_the_threshold_range(&scratch("outputs_nan_bench_graphs"));
    let bench = dir.join("bench");
    let out = epigraph(&[
        "bench",
        "--scenes",
        "spot_colonnade",
        "--variants",
        "epipolar",
        "--profiles",
        "lavapipe",
        "--size",
        "32x18",
        "--frames",
        "1",
        "--warmup",
        "0",
        "--graph",
        &graph,
        "--set",
        "refine_threshold=-1",
        "--out",
        bench.to_str().unwrap(),
    ]);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.starts_with(
            "spot_colonnade lavapipe epipolar: scattering result `scattered_epipolar`: 502 of 576 \
             pixels NaN or infinite, 0 unfilled; "
        ),
        "{stderr}"
    );
    assert_eq!(std::fs::read_dir(&bench).expect("dir").count(), 0);

    let views = dir.join("views");
    let out = epigraph(&[
        "debug-views",
        "--scene",
        "graphs/scenes/spot_colonnade.ron",
        "--graph",
        &graph,
        "--profile",
        "lavapipe",
        "--size",
        "32x18",
        "--set",
        "refine_threshold=-1",
        "--out",
        views.to_str().unwrap(),
    ]);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.starts_with("scattering result `scattered_epipolar`: "),
        "{stderr}"
    );
    assert_eq!(std::fs::read_dir(&views).expect("dir").count(), 0);
}
