//! `epigraph bench` at 64x36 on lavapipe: the CSV's header and rows, the reference's own
//! figures, the epipolar error against it, the JSON and the two charts.

mod cli_support;

use cli_support::{epigraph, scratch, text};

#[test]
fn bench_writes_rows_json_and_charts() {
    let dir = scratch("bench_rows");
    let out = epigraph(&[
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
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let csv = std::fs::read_to_string(dir.join("results.csv")).expect("csv");
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "scene,variant,profile,width,height,frames,frame_ms,time_vs_brute_force,scatter_ms,scatter_vs_brute_force,rmse,psnr_db,p99,frac_over,bytes"
    );
    assert_eq!(lines.len(), 3, "{csv}");
    let fields = |line: &str| line.split(',').map(str::to_owned).collect::<Vec<_>>();
    let reference = fields(lines[1]);
    assert_eq!(
        &reference[..6],
        ["spot_colonnade", "brute_force", "lavapipe", "64", "36", "2"]
    );
    // The reference against itself: ratio 1, no error.
    assert_eq!(reference[7], "1");
    assert_eq!(&reference[9..14], ["1", "0", "inf", "0", "0"]);
    let epipolar = fields(lines[2]);
    assert_eq!(&epipolar[..3], ["spot_colonnade", "epipolar", "lavapipe"]);
    let number = |s: &str| {
        s.parse::<f64>()
            .unwrap_or_else(|_| panic!("not a number: {s}"))
    };
    let (ms, ratio, rmse, psnr) = (
        number(&epipolar[6]),
        number(&epipolar[7]),
        number(&epipolar[10]),
        number(&epipolar[11]),
    );
    println!("epipolar at 64x36: {ms} ms, x{ratio} of brute force, rmse {rmse}, psnr {psnr} dB");
    assert!(ms > 0.0 && ratio > 0.0);
    // Epipolar sampling differs from brute force, but by little in tone-mapped terms.
    assert!(
        rmse > 0.0 && psnr > 30.0 && psnr.is_finite(),
        "rmse {rmse} psnr {psnr}"
    );
    assert!(
        number(&epipolar[14]) > number(&reference[14]),
        "epipolar allocates more"
    );

    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).expect("json"))
            .expect("parses");
    let results = json["results"].as_array().expect("results");
    assert_eq!(results.len(), 2);
    assert!(results[0]["psnr_db"].is_null());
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
fn bench_rejects_unknown_names() {
    let out = epigraph(&["bench", "--scenes", "nowhere", "--size", "16x16"]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert!(
        stderr
            .contains("--scenes: no scene `nowhere` in graphs/scenes; expected one of: point_room"),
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
