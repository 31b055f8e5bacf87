//! `epigraph bench-outdoor` at 64x36 on lavapipe: the valley's outdoor shafts at the chapter's
//! Intel HD 5000 high-performance row, scaled down (64 slices of 64 samples, a 256^2 map,
//! trees of 256 with a longest step of 16), against their brute force.
//!
//! What each test checks:
//! - `bench_outdoor_writes_the_row_and_the_chart`: the exact CSV header and one row: the
//!   size, profile and clock columns; every measured figure finite and positive; PSNR of the
//!   trees' image above 20 dB; the speed-ups the ratios of the times beside them; the
//!   chapter's figures for the row (6.19 ms against 209.6 ms, no trees' figures on an HD
//!   row); the chart a 1800x700 PNG; the console naming the clock
//! - `bench_outdoor_rejects_unknown_profiles_and_scenes_without_air`: an unknown profile
//!   exits 1 naming it and the profile file, before any frame; a scene whose medium is not an
//!   atmosphere (the spot-light colonnade) exits 1 naming the scene and what is missing; an
//!   `--out` that is a file exits 1 naming the flag; a size that is not WxH exits 2 naming it

mod cli_support;

use cli_support::{epigraph, scratch, text};

/// The CSV header, column for column.
const HEADER: &str = "width,height,profile,frames,clock,march_ms,build_ms,whole_ms,\
march_no_trees_ms,build_no_trees_ms,whole_no_trees_ms,brute_ms,speedup_vs_brute,\
trees_march_speedup,trees_march_build_speedup,trees_whole_speedup,psnr_db,p99,psnr_no_trees_db,\
published_gpu,published_ms,published_brute_ms,published_speedup_vs_brute,\
published_trees_march_speedup,published_trees_march_build_speedup,published_trees_whole_speedup";

/// The tiny run's arguments before `--out`: the accuracy sweep on the one scene in the air
/// at two hours.
const TINY: [&str; 24] = [
    "bench-outdoor",
    "--sizes",
    "64x36",
    "--frames",
    "1",
    "--profiles",
    "outdoor_hd_high_performance",
    "--set",
    "slices=64",
    "--set",
    "samples=64",
    "--set",
    "shadow.size=256",
    "--set",
    "minmax_res=256",
    "--set",
    "max_step=16",
    "--accuracy-sizes",
    "64x36",
    "--accuracy-scenes",
    "graphs/scenes/valley_air.ron",
    "--hours",
    "9,16.5",
    "--scene",
];

fn number(s: &str) -> f64 {
    s.parse::<f64>()
        .unwrap_or_else(|_| panic!("not a number: {s:?}"))
}

#[test]
fn bench_outdoor_writes_the_row_and_the_chart() {
    let dir = scratch("bench_outdoor_row");
    let mut args = TINY.to_vec();
    args.extend(["graphs/scenes/valley.ron", "--out", dir.to_str().unwrap()]);
    let out = epigraph(&args);
    let stdout = text(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    println!("{stdout}");
    assert!(
        stdout.contains("clock: isolated per-pass wall clock"),
        "{stdout}"
    );

    let csv = std::fs::read_to_string(dir.join("outdoor.csv")).expect("csv");
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], HEADER);
    assert_eq!(lines.len(), 2, "{csv}");
    let names: Vec<&str> = HEADER.split(',').collect();
    let fields: Vec<&str> = lines[1].split(',').collect();
    assert_eq!(fields.len(), names.len(), "{csv}");
    let field = |name: &str| fields[names.iter().position(|&n| n == name).unwrap()];
    let value = |name: &str| number(field(name));
    assert_eq!(
        &fields[..5],
        [
            "64",
            "36",
            "outdoor_hd_high_performance",
            "1",
            "isolated_wall"
        ]
    );
    // Every measured figure, from march_ms to psnr_no_trees_db.
    for name in &names[5..19] {
        let v = value(name);
        assert!(v.is_finite() && v > 0.0, "{name} = {v}: {csv}");
    }
    assert!(value("psnr_db") > 20.0, "{csv}");
    assert!(value("psnr_no_trees_db") > 20.0, "{csv}");
    // The speed-ups are the ratios of the times in the row (to their rounding).
    let close = |a: f64, b: f64| ((a - b) / b).abs() < 0.01;
    assert!(
        close(
            value("speedup_vs_brute"),
            value("brute_ms") / value("whole_ms")
        ),
        "{csv}"
    );
    assert!(
        close(
            value("trees_march_speedup"),
            value("march_no_trees_ms") / value("march_ms")
        ),
        "{csv}"
    );
    assert!(
        close(
            value("trees_march_build_speedup"),
            (value("march_no_trees_ms") + value("build_no_trees_ms"))
                / (value("march_ms") + value("build_ms"))
        ),
        "{csv}"
    );
    assert!(
        close(
            value("trees_whole_speedup"),
            value("whole_no_trees_ms") / value("whole_ms")
        ),
        "{csv}"
    );
    // The trees' stage holds more passes than the slice origins alone.
    assert!(value("build_ms") > value("build_no_trees_ms"), "{csv}");
    // The chapter's Intel HD 5000 row: 6.19 ms against the brute force's 209.6 ms; it gave
    // the trees' speed-ups for the GTX 680 alone.
    assert_eq!(field("published_gpu"), "Intel HD 5000");
    assert_eq!(value("published_ms"), 6.19);
    assert_eq!(value("published_brute_ms"), 209.6);
    assert_eq!(value("published_speedup_vs_brute"), 33.86);
    for name in &names[23..] {
        assert_eq!(field(name), "", "{name}: {csv}");
    }

    // The sweep: one row an hour, the first profile's, with the sun moved there.
    let accuracy = std::fs::read_to_string(dir.join("accuracy.csv")).expect("accuracy.csv");
    let rows: Vec<Vec<&str>> = accuracy.lines().map(|l| l.split(',').collect()).collect();
    assert_eq!(
        rows[0].join(","),
        "width,height,profile,scene,hours,psnr_db,p99"
    );
    assert_eq!(rows.len(), 3, "{accuracy}");
    for (row, hours) in rows[1..].iter().zip(["9", "16.5"]) {
        assert_eq!(
            row[..5],
            [
                "64",
                "36",
                "outdoor_hd_high_performance",
                "graphs/scenes/valley_air.ron",
                hours
            ]
        );
        let psnr = number(row[5]);
        assert!(psnr > 20.0 && psnr.is_finite(), "{accuracy}");
    }
    assert_ne!(rows[1][5], rows[2][5], "the sun moved: {accuracy}");

    let chart = dir.join("outdoor_speed_accuracy.png");
    let bytes = std::fs::read(&chart).expect("chart");
    assert!(bytes.starts_with(b"\x89PNG\r\n\x1a\n"), "not a PNG");
    let image = image::load_from_memory(&bytes).expect("decodes");
    assert_eq!((image.width(), image.height()), (1800, 700));
}

#[test]
fn bench_outdoor_rejects_unknown_profiles_and_scenes_without_air() {
    let dir = scratch("bench_outdoor_errors");
    let out = epigraph(&[
        "bench-outdoor",
        "--sizes",
        "64x36",
        "--profiles",
        "outdoor_hd_high_performance,outdoor_no_such",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("no profile `outdoor_no_such`") && stderr.contains("graphs/profiles.ron:"),
        "{stderr}"
    );
    assert!(!dir.join("outdoor.csv").exists());

    let out = epigraph(&[
        "bench-outdoor",
        "--scene",
        "graphs/scenes/spot_colonnade.ron",
        "--sizes",
        "64x36",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("graphs/scenes/spot_colonnade.ron")
            && stderr.contains("not a planet's atmosphere"),
        "{stderr}"
    );
    assert!(!dir.join("outdoor.csv").exists());

    // An --out that is a file is refused, naming the flag, before the scene is read.
    let file = dir.join("a_file");
    std::fs::write(&file, b"x").unwrap();
    let out = epigraph(&["bench-outdoor", "--out", file.to_str().unwrap()]);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("--out") && stderr.contains("is not a directory"),
        "{stderr}"
    );

    // A size that is not WxH is refused by the parser (exit 2), naming it.
    let out = epigraph(&[
        "bench-outdoor",
        "--sizes",
        "64x36,64",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("`64`: expected WxH"));
}
