//! `epigraph bench --light-counts` on graphs/scenes/eight_lights.ron at 32x18 on lavapipe, one
//! frame, a 256^2 ground truth: every scene once per light count with its first N lights.
//!
//! What each test checks:
//! - `light_counts_give_rows_a_chart_and_a_report`: the CSV's `lights` column (fourth), one
//!   row per variant and count (epipolar and froxel at 1 and 2 lights), each with finite
//!   positive frame and scattering times and a finite PSNR against its own count's ground
//!   truth; the JSON's `lights`; the chart (three panels of 1000x420) and report.html's
//!   `lights` section with the chart inline and a table row per run; the printed table against
//!   light count naming the clock
//! - `a_light_count_above_the_scenes_is_an_error`: 9 of eight_lights names the scene and its
//!   8 lights (exit 1, nothing written); 0 is refused by the flag's parser (exit 2)

mod cli_support;

use cli_support::{epigraph, scratch, text};

/// `bench` of eight_lights at 32x18, one frame, no warm-up, a 256^2 ground truth of one step a
/// texel, with `counts` and `variants`, into `dir`.
fn bench_args<'a>(counts: &'a str, variants: &'a str, dir: &'a str) -> Vec<&'a str> {
    vec![
        "bench",
        "--scenes",
        "eight_lights",
        "--variants",
        variants,
        "--profiles",
        "lavapipe",
        "--light-counts",
        counts,
        "--size",
        "32x18",
        "--frames",
        "1",
        "--warmup",
        "0",
        "--truth-shadow",
        "256",
        "--truth-substeps",
        "1",
        "--out",
        dir,
    ]
}

fn number(s: &str) -> f64 {
    s.parse::<f64>()
        .unwrap_or_else(|_| panic!("not a number: {s}"))
}

#[test]
fn light_counts_give_rows_a_chart_and_a_report() {
    let dir = scratch("bench_light_counts");
    let out = epigraph(&bench_args("1,2", "epipolar,froxel", dir.to_str().unwrap()));
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);

    let csv = std::fs::read_to_string(dir.join("results.csv")).expect("csv");
    let lines: Vec<&str> = csv.lines().collect();
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(header[..4], ["scene", "variant", "profile", "lights"]);
    let column = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let rows: Vec<Vec<&str>> = lines[1..].iter().map(|l| l.split(',').collect()).collect();
    let keys: Vec<(&str, &str)> = rows.iter().map(|r| (r[1], r[3])).collect();
    assert_eq!(
        keys,
        [
            ("epipolar", "1"),
            ("froxel", "1"),
            ("epipolar", "2"),
            ("froxel", "2")
        ],
        "{csv}"
    );
    for r in &rows {
        assert_eq!(r[0], "eight_lights", "{csv}");
        for name in ["frame_ms", "scatter_ms", "wall_ms", "time_vs_brute_force"] {
            let v = number(r[column(name)]);
            assert!(v.is_finite() && v > 0.0, "{name} {v}: {csv}");
        }
        let psnr = number(r[column("psnr_db")]);
        println!("{} with {} lights: psnr {psnr:.2} dB", r[1], r[3]);
        assert!(psnr.is_finite() && psnr > 15.0, "{csv}");
    }

    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).expect("json"))
            .expect("parses");
    let lights: Vec<u64> = json["results"]
        .as_array()
        .expect("results")
        .iter()
        .filter_map(|r| r["lights"].as_u64())
        .collect();
    assert_eq!(lights, [1, 1, 2, 2]);

    let chart = image::open(dir.join("lights_eight_lights_32x18_raster.png")).expect("chart");
    assert_eq!((chart.width(), chart.height()), (1000, 3 * 420));
    let html = std::fs::read_to_string(dir.join("report.html")).expect("report");
    let section = html
        .split("<section id=\"lights\">")
        .nth(1)
        .and_then(|s| s.split("</section>").next())
        .expect("the lights section");
    assert!(
        section.contains(
            "<img alt=\"eight_lights at 32x18, raster scene passes: against light count\""
        ) && section.contains("src=\"data:image/png;base64,"),
        "{section}"
    );
    assert_eq!(
        section.matches("<td class=\"l\">eight_lights</td>").count(),
        4
    );
    assert!(!html.contains("<link") && !html.contains("<script"));

    assert!(
        stdout.contains("against light count on ") && stdout.contains("(timestamps clock)"),
        "{stdout}"
    );
    assert!(stdout.contains("lights  2  frame"), "{stdout}");
}

#[test]
fn a_light_count_above_the_scenes_is_an_error() {
    let dir = scratch("bench_light_counts_above");
    let out = epigraph(&bench_args("1,9", "epipolar", dir.to_str().unwrap()));
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("--light-counts 9: scene `eight_lights` has 8 lights, fewer than 9"),
        "{stderr}"
    );
    assert!(!dir.join("results.csv").exists());

    let out = epigraph(&bench_args("0,2", "epipolar", dir.to_str().unwrap()));
    assert_eq!(out.status.code(), Some(2));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("--light-counts") && stderr.contains("must be at least 1"),
        "{stderr}"
    );
}
