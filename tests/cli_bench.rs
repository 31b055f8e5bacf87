//! `epigraph bench` at 64x36 on lavapipe: the CSV's header and rows, the reference's own
//! figures, the epipolar error against it, the JSON and the two charts; the frame wall clock
//! under either clock, and per-pass wall times that add up under `--clock isolated`.
//!
//! What each test checks:
//! - `bench_writes_rows_json_and_charts`: exact CSV header (the scene's light count fourth);
//!   the reference row's time ratios 1;
//!   both rows measured against one ground truth (the brute force with a 4096^2 shadow map):
//!   the brute force at the profile's 256^2 map is off it but closer than epipolar sampling
//!   on the same map; the epipolar row's PSNR above 30 dB and more bytes; JSON stages; chart
//!   sizes
//! - `bench_rejects_unknown_names`: unknown scene (lists the scenes), variant, profile

mod cli_support;

use cli_support::{epigraph, scratch, text};
use std::path::{Path, PathBuf};

/// Benches brute force and epipolar on spot_colonnade at 64x36, two frames, with `extra`
/// arguments, into a fresh `dir`; returns it with stdout.
fn bench(test: &str, extra: &[&str]) -> (PathBuf, String) {
    let dir = scratch(test);
    let mut args = vec![
        "bench",
        "--scenes",
        "spot_colonnade",
        "--variants",
        "brute_force,epipolar",
        "--profiles",
        "lavapipe",
        "--size",
        "64x36",
        "--frames",
        "2",
        "--out",
        dir.to_str().unwrap(),
    ];
    args.extend(extra);
    let out = epigraph(&args);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    (dir, text(&out.stdout))
}

fn number(s: &str) -> f64 {
    s.parse::<f64>()
        .unwrap_or_else(|_| panic!("not a number: {s}"))
}

fn results(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).expect("json"))
        .expect("parses")
}

#[test]
fn bench_writes_rows_json_and_charts() {
    let (dir, stdout) = bench("bench_rows", &[]);
    let csv = std::fs::read_to_string(dir.join("results.csv")).expect("csv");
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "scene,variant,profile,lights,width,height,frames,frame_ms,time_vs_brute_force,scatter_ms,scatter_vs_brute_force,rmse,psnr_db,p99,frac_over,bytes,wall_ms,wall_vs_brute_force,truth_shadow,truth_substeps"
    );
    assert_eq!(lines.len(), 3, "{csv}");
    let fields = |line: &str| line.split(',').map(str::to_owned).collect::<Vec<_>>();
    let reference = fields(lines[1]);
    assert_eq!(
        &reference[..7],
        [
            "spot_colonnade",
            "brute_force",
            "lavapipe",
            "1",
            "64",
            "36",
            "2"
        ]
    );
    // The timing reference against itself: ratio 1; its error is the 256^2 shadow map's
    // against the 4096^2 ground truth, small but not zero.
    assert_eq!(reference[8], "1");
    assert_eq!(reference[10], "1");
    let (reference_rmse, reference_psnr) = (number(&reference[11]), number(&reference[12]));
    println!("brute force 256^2 against the 4096^2 truth: rmse {reference_rmse}, psnr {reference_psnr} dB");
    assert!(reference_rmse > 0.0 && reference_psnr > 30.0, "{csv}");
    assert!(number(&reference[16]) > 0.0, "{csv}");
    assert_eq!(reference[17], "1");
    assert_eq!(reference[18], "4096");
    let epipolar = fields(lines[2]);
    assert_eq!(&epipolar[..3], ["spot_colonnade", "epipolar", "lavapipe"]);
    let (ms, ratio, rmse, psnr) = (
        number(&epipolar[7]),
        number(&epipolar[8]),
        number(&epipolar[11]),
        number(&epipolar[12]),
    );
    println!("epipolar at 64x36: {ms} ms, x{ratio} of brute force, rmse {rmse}, psnr {psnr} dB");
    assert!(ms > 0.0 && ratio > 0.0);
    assert!(
        number(&epipolar[16]) > 0.0 && number(&epipolar[17]) > 0.0,
        "{csv}"
    );
    assert!(
        stdout.contains(" wall ") && stdout.contains("(timestamps clock)"),
        "{stdout}"
    );
    // Epipolar sampling differs from brute force, but by little in tone-mapped terms.
    assert!(
        rmse > 0.0 && psnr > 30.0 && psnr.is_finite(),
        "rmse {rmse} psnr {psnr}"
    );
    assert!(
        number(&epipolar[15]) > number(&reference[15]),
        "epipolar allocates more"
    );
    // One ground truth: sampling adds error on top of the shared shadow map's.
    assert!(rmse > reference_rmse, "{csv}");
    assert_eq!(epipolar[18], "4096");
    assert_eq!(epipolar[19], "2");

    let json = results(&dir);
    assert_eq!(json["clock"], "timestamps");
    let results = json["results"].as_array().expect("results");
    assert_eq!(results.len(), 2);
    for row in results {
        assert!(row["wall_ms"].as_f64().is_some_and(|w| w > 0.0), "{row}");
        // Timestamps clock: GPU times per pass, no per-pass wall clock.
        let passes = row["passes"].as_array().expect("passes");
        assert!(passes.iter().all(|p| p["wall_ms"].is_null()), "{row}");
    }
    assert!(results[0]["psnr_db"].as_f64().is_some_and(f64::is_finite));
    assert_eq!(results[1]["truth_shadow"], 4096);
    let stages: Vec<&str> = results[1]["stages"]
        .as_array()
        .expect("stages")
        .iter()
        .filter_map(|s| s["stage"].as_str())
        .collect();
    assert!(
        stages.contains(&"ray march") && stages.contains(&"min/max trees"),
        "{stages:?}"
    );
    assert!(json["adapter"].as_str().is_some_and(|a| !a.is_empty()));

    let chart = image::open(dir.join("speed_accuracy.png")).expect("chart");
    assert_eq!((chart.width(), chart.height()), (1000, 700));
    let stages = image::open(dir.join("stages.png")).expect("stages chart");
    assert_eq!((stages.width(), stages.height()), (1200, 120 + 34 * 2));
}

#[test]
fn isolated_clock_times_each_pass_by_wall_clock() {
    let (dir, stdout) = bench("bench_isolated", &["--clock", "isolated"]);
    assert!(stdout.contains("(isolated clock)"), "{stdout}");
    let json = results(&dir);
    assert_eq!(json["clock"], "isolated");
    let results = json["results"].as_array().expect("results");
    assert_eq!(results.len(), 2);
    for row in results {
        let wall = row["wall_ms"].as_f64().expect("wall_ms");
        assert!(wall > 0.0, "{row}");
        // No timestamps in isolated frames; the scattering time is wall clock.
        assert!(row["frame_ms"].is_null(), "{row}");
        assert!(
            row["scatter_ms"]
                .as_f64()
                .is_some_and(|s| s > 0.0 && s < wall),
            "{row}"
        );
        // The point-light table is cached: built in the warm-up, skipped in timed frames.
        let (timed, skipped): (Vec<&serde_json::Value>, Vec<&serde_json::Value>) = row["passes"]
            .as_array()
            .expect("passes")
            .iter()
            .partition(|p| p["wall_ms"].is_f64());
        let skipped: Vec<&str> = skipped.iter().filter_map(|p| p["name"].as_str()).collect();
        assert_eq!(skipped, ["point_light_table"], "{row}");
        let passes: Vec<f64> = timed.iter().filter_map(|p| p["wall_ms"].as_f64()).collect();
        assert!(passes.iter().all(|&w| w > 0.0), "{passes:?}");
        // Each frame's wall clock is the sum of its passes'; over two frames the medians are
        // means, which add up.
        let sum: f64 = passes.iter().sum();
        assert!(
            ((sum - wall) / wall).abs() < 1e-6,
            "passes sum to {sum} ms, the frame took {wall} ms"
        );
    }
    let csv = std::fs::read_to_string(dir.join("results.csv")).expect("csv");
    let epipolar: Vec<&str> = csv
        .lines()
        .nth(2)
        .expect("epipolar row")
        .split(',')
        .collect();
    assert_eq!(epipolar[7], "", "no timestamp frame time: {csv}");
    assert!(
        number(epipolar[16]) > 0.0 && number(epipolar[17]) > 0.0,
        "{csv}"
    );
}

#[test]
fn bench_rejects_unknown_names() {
    let out = epigraph(&["bench", "--scenes", "nowhere", "--size", "16x16"]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains(
            "--scenes: no scene `nowhere` in graphs/scenes; expected one of: atrium, eight_lights, foliage_screen"
        ),
        "{stderr}"
    );

    let out = epigraph(&["bench", "--variants", "trees", "--size", "16x16"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("--variants: unknown variant `trees`"));

    let out = epigraph(&["bench", "--profiles", "fastest", "--size", "16x16"]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("graphs/profiles.ron:") && stderr.contains("fastest"),
        "{stderr}"
    );
}
