//! `epigraph bench --suite` on lavapipe: the shipped quick suite's report, results and
//! checks; `--resume` after an interruption; suite-file errors at `file:line:column`.
//!
//! What each test checks:
//! - `quick_suite_reports_every_run_with_its_charts_tables_and_images`: every run of the
//!   suite (2 scenes x 3 variants, lavapipe on both scene paths and high_quality on the
//!   raster one) in results.json, the CSV and the report, every section id present, only
//!   data URIs, every figure finite, the references' ratios 1, the scene passes of the
//!   run's path, high_quality closer to the truth than lavapipe, every memory check and
//!   stability case passing, adapter, clock, uniform binding and commit recorded
//! - `resume_reruns_only_the_runs_whose_rows_are_missing`: a deleted row is run again and no
//!   other; rows made under other settings are not kept; without --resume everything runs
//! - `a_malformed_suite_is_an_error_at_its_position`: RON syntax, unknown field
//! - `unknown_names_in_a_suite_are_errors_naming_them`: scene, variant, profile, size, scene
//!   path, each at its line and column, all reported at once; an unknown suite name lists
//!   the shipped suites
//! - `what_a_suite_cannot_run_is_an_error_at_its_value`: a scene with meshes on the ray-cast
//!   path, a per-size entry and skip patterns naming what the suite does not run, a negative
//!   budget, an unknown stability case

mod cli_support;

use cli_support::{epigraph, scratch, text};
use std::path::{Path, PathBuf};
use std::time::{Instant, SystemTime};

const SECTIONS: [&str; 8] = [
    "summary",
    "runs",
    "scene-paths",
    "speed-accuracy",
    "stages",
    "memory",
    "stability",
    "images",
];

fn read_json(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).expect("parses")
}

/// The text of section `id` of the report.
fn section<'a>(html: &'a str, id: &str) -> &'a str {
    let start = html
        .find(&format!("<section id=\"{id}\">"))
        .unwrap_or_else(|| panic!("no section {id}"));
    let end = html[start..].find("</section>").expect("closed") + start;
    &html[start..end]
}

fn finite(row: &serde_json::Value, field: &str) -> f64 {
    let v = row[field]
        .as_f64()
        .unwrap_or_else(|| panic!("{field} is not a number: {row}"));
    assert!(v.is_finite(), "{field}: {v}");
    v
}

#[test]
fn quick_suite_reports_every_run_with_its_charts_tables_and_images() {
    let dir = scratch("suite_quick");
    let started = Instant::now();
    let out = epigraph(&["bench", "--suite", "quick", "--out", dir.to_str().unwrap()]);
    let seconds = started.elapsed().as_secs_f64();
    println!("the quick suite took {seconds:.1} s");
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(stdout.contains("ran 18 of 18 runs"), "{stdout}");

    let json = read_json(&dir.join("results.json"));
    assert_eq!(json["suite"], "quick");
    assert_eq!(json["clock"], "timestamps");
    let binding = json["uniform_binding"].as_str().expect("binding");
    assert!(
        ["uniform", "storage", "storage-copied"].contains(&binding),
        "{binding}"
    );
    let adapter = json["adapter"].as_str().expect("adapter");
    let rows = json["results"].as_array().expect("results");
    // high_quality runs on the raster path alone (the suite skips its ray-cast runs).
    let mut keys = Vec::new();
    for scene in ["spot_colonnade", "sun_occluders"] {
        for (path, profile) in [
            ("raster", "lavapipe"),
            ("raster", "high_quality"),
            ("raycast", "lavapipe"),
        ] {
            for variant in ["brute_force", "epipolar", "froxel"] {
                keys.push((scene, path, profile, variant));
            }
        }
    }
    assert_eq!(rows.len(), keys.len(), "{json}");
    let html = std::fs::read_to_string(dir.join("report.html")).expect("report");
    for key in &keys {
        let (scene, path, profile, variant) = *key;
        let row = rows
            .iter()
            .find(|r| {
                (r["scene"].as_str(), r["scene_path"].as_str()) == (Some(scene), Some(path))
                    && (r["profile"].as_str(), r["variant"].as_str())
                        == (Some(profile), Some(variant))
            })
            .unwrap_or_else(|| panic!("no row {key:?}"));
        assert_eq!((&row["width"], &row["height"]), (&64.into(), &36.into()));
        for field in [
            "frame_ms",
            "wall_ms",
            "scatter_ms",
            "rmse",
            "p99",
            "frac_over",
        ] {
            assert!(finite(row, field) >= 0.0, "{field} {row}");
        }
        for field in [
            "time_vs_brute_force",
            "wall_vs_brute_force",
            "scatter_vs_brute_force",
        ] {
            let ratio = finite(row, field);
            assert!(ratio > 0.0, "{field} {row}");
            if variant == "brute_force" {
                assert_eq!(ratio, 1.0, "{field} {row}");
            }
        }
        assert!(finite(row, "psnr_db") > 10.0, "{row}");
        // The scene path switched the scene passes.
        let passes: Vec<&str> = row["passes"]
            .as_array()
            .expect("passes")
            .iter()
            .filter_map(|p| p["name"].as_str())
            .collect();
        assert_eq!(
            passes.contains(&"camera_raster"),
            path == "raster",
            "{passes:?}"
        );
        assert_eq!(passes.contains(&"camera"), path == "raycast", "{passes:?}");
        let memory = &row["memory"];
        assert!(memory["allocated_bytes"].as_u64().is_some_and(|b| b > 0));
        assert_eq!(row["bytes"], memory["allocated_bytes"], "{row}");
        // The report lists the run in its images section with its image and error map.
        let images = section(&html, "images");
        let label = format!("{path} {profile} {variant}");
        assert!(images.contains(&format!("alt=\"{label}\"")), "{label}");
        assert!(
            images.contains(&format!("alt=\"{label}: error\"")),
            "{label}"
        );
    }
    // The denser profile is closer to the ground truth than the small one.
    let rmse = |scene: &str, profile: &str| {
        let row = rows.iter().find(|r| {
            (r["scene"] == scene && r["profile"] == profile)
                && (r["variant"] == "epipolar" && r["scene_path"] == "raster")
        });
        finite(row.expect("epipolar"), "rmse")
    };
    for scene in ["spot_colonnade", "sun_occluders"] {
        assert!(
            rmse(scene, "high_quality") < rmse(scene, "lavapipe"),
            "{scene}"
        );
    }

    // The CSV: the bench's columns and the environment's, one line per run.
    let csv = std::fs::read_to_string(dir.join("results.csv")).expect("csv");
    let lines: Vec<&str> = csv.lines().collect();
    assert!(
        lines[0].ends_with(",truth_substeps,scene_path,uniform_binding,adapter,clock"),
        "{}",
        lines[0]
    );
    assert_eq!(lines.len(), keys.len() + 1);
    let tail = format!(",{binding},\"{adapter}\",timestamps");
    assert!(lines[1..].iter().all(|l| l.ends_with(&tail)), "{csv}");

    // The report: every section, nothing external, the environment.
    for id in SECTIONS {
        section(&html, id);
    }
    assert!(!html.contains("<link") && !html.contains("<script"));
    let sources: Vec<&str> = html.split("src=\"").skip(1).collect();
    assert!(sources
        .iter()
        .all(|s| s.starts_with("data:image/png;base64,")));
    // Two charts (one per scene path), a truth per scene, an image and error map per run.
    assert_eq!(sources.len(), 2 + 2 + 2 * keys.len());
    let summary = section(&html, "summary");
    for text in [adapter, binding, "timestamps", "bench --suite quick"] {
        assert!(summary.contains(text), "{text}: {summary}");
    }
    let commit = summary
        .split("git commit</td><td class=\"l\">")
        .nth(1)
        .expect("commit");
    assert!(
        commit[..40].chars().all(|c| c.is_ascii_hexdigit()),
        "{commit}"
    );
    let paths = section(&html, "scene-paths");
    // One line per scene x profile x variant, both paths on it.
    let mut lines: Vec<_> = keys.iter().map(|&(s, _, p, v)| (s, p, v)).collect();
    lines.sort();
    lines.dedup();
    assert_eq!(paths.matches("<tr>").count(), 1 + lines.len(), "{paths}");
    let stages = section(&html, "stages");
    assert_eq!(stages.matches("class=\"bar\"").count(), keys.len());
    // Every memory check passes: three a run, and high_quality's epipolar and froxel
    // technique memory within the 88 MiB budget (lavapipe has none).
    let memory = section(&html, "memory");
    let passes = memory.matches("class=\"pass\"").count();
    assert_eq!(passes, 3 * keys.len() + 2, "{memory}");
    assert_eq!(memory.matches("no budget").count(), 2, "{memory}");
    assert!(!memory.contains("class=\"fail\"") && memory.contains("88 MiB at 2560x1600"));
    // Two stability cases of the colonnade, both within their bounds.
    let stability = json["stability"].as_array().expect("stability");
    assert_eq!(stability.len(), 2);
    for line in stability {
        assert_eq!(line["pass"], true, "{line}");
        assert!(finite(line, "max_error") > 0.0, "{line}");
        finite(line, "max_temporal");
    }
    let table = section(&html, "stability");
    assert_eq!(table.matches("class=\"pass\"").count(), 2, "{table}");
}

/// A two-run suite (brute force and epipolar, 32x18, ray-cast) in `dir`.
fn tiny_suite(dir: &Path) -> PathBuf {
    let path = dir.join("tiny.ron");
    let text = r#"(
    version: 1,
    scenes: ["spot_colonnade"],
    variants: ["epipolar"],
    profiles: ["lavapipe"],
    sizes: ["32x18"],
    scene_paths: ["raycast"],
    frames: 1,
    truth_shadow: 512,
)"#;
    std::fs::write(&path, text).expect("suite");
    path
}

fn modified(path: &Path) -> SystemTime {
    std::fs::metadata(path)
        .and_then(|m| m.modified())
        .expect("mtime")
}

#[test]
fn resume_reruns_only_the_runs_whose_rows_are_missing() {
    let dir = scratch("suite_resume");
    let suite = tiny_suite(&dir);
    let out_dir = dir.join("out");
    let bench = |extra: &[&str]| {
        let mut args = vec!["bench", "--suite", suite.to_str().unwrap()];
        args.extend(["--out", out_dir.to_str().unwrap()]);
        args.extend(extra);
        let out = epigraph(&args);
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
        text(&out.stdout)
    };
    let stdout = bench(&[]);
    assert!(stdout.contains("ran 2 of 2 runs"), "{stdout}");
    let runs = out_dir.join("runs");
    let reference = runs.join("32x18-raycast-spot_colonnade-lavapipe-brute_force.json");
    let epipolar = runs.join("32x18-raycast-spot_colonnade-lavapipe-epipolar.json");
    let kept = (
        modified(&reference),
        std::fs::read(&reference).expect("row"),
    );
    std::fs::remove_file(&epipolar).expect("remove");

    let stdout = bench(&["--resume"]);
    assert!(stdout.contains("ran 1 of 2 runs (1 kept"), "{stdout}");
    assert!(stdout.contains("ran 32x18-raycast-spot_colonnade-lavapipe-epipolar"));
    assert!(!stdout.contains("ran 32x18-raycast-spot_colonnade-lavapipe-brute_force"));
    assert_eq!(
        (
            modified(&reference),
            std::fs::read(&reference).expect("row")
        ),
        kept
    );
    assert!(epipolar.is_file());
    // The report is built from both rows, the kept one's ratio to itself still 1.
    let json = read_json(&out_dir.join("results.json"));
    let rows = json["results"].as_array().expect("results");
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[0]["variant"], "brute_force");
    assert_eq!(rows[0]["time_vs_brute_force"], 1.0);
    assert!(finite(&rows[1], "time_vs_brute_force") > 0.0);

    // Nothing to do: every row is there.
    assert!(bench(&["--resume"]).contains("ran 0 of 2 runs (2 kept"));
    // Rows made under other settings are not kept, and neither is anything without --resume.
    assert!(bench(&["--resume", "--set", "table.size=32"]).contains("ran 2 of 2 runs"));
    assert!(bench(&[]).contains("ran 2 of 2 runs"));
}

/// Runs a suite file with `text` and returns the failure's stderr.
fn suite_error(test: &str, text_of_suite: &str) -> (String, String) {
    let dir = scratch(test);
    let path = dir.join("broken.ron");
    std::fs::write(&path, text_of_suite).expect("suite");
    let out = epigraph(&[
        "bench",
        "--suite",
        path.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stdout));
    assert!(!dir.join("report.html").exists());
    (path.display().to_string(), text(&out.stderr))
}

#[test]
fn a_malformed_suite_is_an_error_at_its_position() {
    // An unclosed list (`variants` is where a string was expected) and a misspelt field.
    let cases = [
        (
            "suite_malformed",
            "(\n    version: 1,\n    scenes: [\"spot_colonnade\",\n    variants: [],\n)",
            "4:5: RON: Expected string",
        ),
        (
            "suite_unknown_field",
            "(\n    version: 1,\n    scenes: [],\n    variants: [],\n    frame: 2,\n)",
            "5:5: RON: Unexpected field named `frame`",
        ),
    ];
    for (test, suite, at) in cases {
        let (file, stderr) = suite_error(test, suite);
        assert!(stderr.starts_with(&format!("{file}:{at}")), "{stderr}");
    }
}

#[test]
fn unknown_names_in_a_suite_are_errors_naming_them() {
    let (file, stderr) = suite_error(
        "suite_unknown_names",
        r#"(
    version: 1,
    scenes: ["spot_colonnade", "nowhere"],
    variants: ["epipolar", "trees"],
    profiles: ["fastest"],
    sizes: ["32x18", "big"],
    scene_paths: ["raycast", "painted"],
)"#,
    );
    let lines: Vec<&str> = stderr.lines().collect();
    let expect = [
        (6, 22, "`big`: expected WxH"),
        (7, 30, "`painted`: expected raster or raycast"),
        (
            3,
            32,
            "no scene `nowhere` in graphs/scenes; expected one of: ",
        ),
        (4, 28, "unknown variant `trees`"),
        (5, 16, "no profile `fastest`; expected one of: "),
    ];
    for (line, column, message) in expect {
        let at = format!("{file}:{line}:{column}: ");
        assert!(
            lines
                .iter()
                .any(|l| l.starts_with(&at) && l.contains(message)),
            "{at}{message}\n{stderr}"
        );
    }
    assert!(stderr.contains("spot_colonnade, stained_glass"), "{stderr}");
    let out = epigraph(&["bench", "--suite", "nonesuch"]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("no suite graphs/suites/nonesuch.ron"),
        "{stderr}"
    );
    assert!(stderr.contains("full, quick"), "{stderr}");
}

#[test]
fn what_a_suite_cannot_run_is_an_error_at_its_value() {
    let (file, stderr) = suite_error(
        "suite_cannot_run",
        r#"(
    version: 1,
    scenes: ["atrium"],
    variants: ["epipolar"],
    profiles: ["lavapipe"],
    sizes: ["32x18"],
    per_size: { "64x36": (frames: 1) },
    skip: [(scene: "spot_colonnade", size: "16x9")],
    memory_budgets: [(profile: "lavapipe", size: "32x18", mib: -1.0)],
    stability: (size: "32x18", profile: "lavapipe", variants: ["epipolar"], cases: ["wobble"]),
)"#,
    );
    let expect = [
        (
            3,
            14,
            "scene `atrium` brings meshes, which only the `raster` scene path draws",
        ),
        (7, 26, "`64x36` is not one of `sizes`"),
        (8, 20, "`spot_colonnade` is not one of the suite's scenes"),
        (8, 44, "`16x9` is not one of `sizes`"),
        (9, 64, "expected a positive number of MiB"),
        (
            10,
            85,
            "no case `wobble`; expected one of: light_across_screen_border",
        ),
    ];
    for (line, column, message) in expect {
        let at = format!("{file}:{line}:{column}: {message}");
        assert!(stderr.lines().any(|l| l.starts_with(&at)), "{at}\n{stderr}");
    }
    assert_eq!(stderr.lines().count(), expect.len(), "{stderr}");
}
