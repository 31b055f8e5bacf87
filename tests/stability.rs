//! The stability suite at a tiny size on lavapipe: every case of docs/technique.md section 7 over
//! three sweep positions, held to the `lavapipe` profile's bounds (the outdoor cases are
//! tests/outdoor_stability.rs), and the command over every case.

mod stability_support;

use stability_support::settings;
use std::path::PathBuf;

use epigraph_frame::stability::report::{failing, summary};
use epigraph_frame::stability::{cases_for, run_cases, CASES};
use epigraph_frame::{open_gpu, Variant};

#[test]
fn every_case_stays_finite_filled_close_and_steady() {
    let gpu = open_gpu(wgpu::Features::FLOAT32_FILTERABLE | wgpu::Features::FLOAT32_BLENDABLE)
        .unwrap_or_else(|e| panic!("the stability suite needs an adapter (lavapipe): {e}"));
    let s = settings(3);
    let rows = run_cases(&gpu, &s, CASES, |_, run| {
        let worst = run.worst.as_ref().expect("a worst frame");
        assert_eq!((worst.variant.width, worst.variant.height), (96, 54));
        Ok(())
    })
    .unwrap_or_else(|e| panic!("{e}"));
    println!("{}", summary(&rows));
    assert_eq!(rows.len(), 3 * CASES.len());
    let failed = failing(&rows);
    assert!(failed.is_empty(), "failing rows:\n{}", failed.join("\n"));
    // The brute-force reference had light to compare against in every frame.
    assert!(rows
        .iter()
        .all(|r| r.figures.error.is_finite() && r.moved.error.is_finite() && r.temporal > 0.0));
}

/// Runs `epigraph stability` at 96x54, one position per case, into a fresh directory.
fn command(dir: &str, extra: &[&str]) -> (std::process::Output, PathBuf) {
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(dir);
    let _ = std::fs::remove_dir_all(&out);
    let mut args = vec!["stability", "--size", "96x54", "--positions", "1", "--out"];
    let out_arg = out.to_string_lossy().into_owned();
    args.push(&out_arg);
    args.extend_from_slice(extra);
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_epigraph"))
        .args(&args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs");
    (output, out)
}

#[test]
fn the_command_writes_the_csv_and_worst_frames_and_fails_on_a_broken_bound() {
    let (ok, dir) = command("stability_ok", &[]);
    let stderr = String::from_utf8_lossy(&ok.stderr);
    assert_eq!(ok.status.code(), Some(0), "{stderr}");
    let text = std::fs::read_to_string(dir.join("stability.csv")).expect("csv");
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].ends_with(",pass"), "{}", lines[0]);
    // The indoor cases, then the outdoor ones: epipolar sampling draws the valley's shafts.
    let cases: Vec<_> = cases_for(Variant::by_name("epipolar").expect("epipolar")).collect();
    assert!(cases.len() > CASES.len());
    assert_eq!(lines.len(), 1 + cases.len());
    assert!(lines[1..].iter().all(|l| l.ends_with(",true")), "{text}");
    for case in &cases {
        for variant in ["epipolar", "brute_force"] {
            let png = dir.join(format!("{}_worst_{variant}.png", case.name));
            assert!(png.is_file(), "{}", png.display());
        }
    }
    // No frame is within a millionth of brute force: every row fails and the exit code says so.
    let (bad, dir) = command("stability_bad", &["--error-bound", "1e-6"]);
    assert_eq!(bad.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&bad.stderr);
    let n = cases.len();
    assert!(
        stderr.contains(&format!("{n} of {n} rows fail their bounds")),
        "{stderr}"
    );
    let text = std::fs::read_to_string(dir.join("stability.csv")).expect("csv");
    assert_eq!(text.lines().filter(|l| l.ends_with(",false")).count(), n);
}
