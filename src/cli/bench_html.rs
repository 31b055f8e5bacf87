//! The suite's self-contained report.html: where and how it ran, every run's figures, the
//! scene paths side by side, the speed-against-accuracy charts (PNG data URIs), per-stage
//! bars, then the memory, stability and image sections of [`super::bench_html_checks`].
//! Inline CSS, no external file.

use super::bench_html_checks::{images_section, memory_section, stability_section};
use super::bench_html_table::{esc, head, labels, left, left_html, mib, ms, section, table, times};
use super::bench_images::png_data_uri;
use super::bench_lights_html::lights_section;
use super::bench_measure::Clock;
use super::bench_provenance::{command_line, git_commit, utc_now};
use super::bench_report::{BenchEnv, BenchRow};
use super::bench_resume::RunStore;
use super::bench_stability::CaseLine;
use super::bench_suite::Suite;
use super::bench_suite_runs::SuiteRun;
use epigraph_frame::stages::STAGES;
use std::fmt::Write;
use std::path::PathBuf;

/// What the report shows.
pub struct ReportInput<'a> {
    /// The suite.
    pub suite: &'a Suite,
    /// Its runs, in order.
    pub runs: &'a [SuiteRun],
    /// Their rows, in the same order, ratios filled.
    pub rows: &'a [BenchRow],
    /// Adapter, driver, clock, uniform binding.
    pub env: &'a BenchEnv,
    /// The speed-against-accuracy charts.
    pub charts: &'a [Chart],
    /// The charts against light count (none without `light_counts`).
    pub light_charts: &'a [Chart],
    /// The stability lines.
    pub stability: &'a [CaseLine],
    /// Where the runs' images are.
    pub store: &'a RunStore,
    /// Seconds this invocation took.
    pub seconds: f64,
}

/// A chart PNG and its caption.
pub struct Chart {
    /// Caption.
    pub title: String,
    /// The PNG file.
    pub file: PathBuf,
}

/// The reports' inline CSS.
pub const STYLE: &str = "body{font-family:sans-serif;margin:1.5em;color:#222}\
table{border-collapse:collapse;margin:.5em 0 1.5em}\
td,th{border:1px solid #ccc;padding:2px 6px;font-size:13px;text-align:right}\
th{background:#eee}td.l,th.l{text-align:left}\
.pass{color:#070}.fail{color:#b00;font-weight:bold}\
.bar{display:flex;width:600px;height:14px;background:#f4f4f4}\
.bar div{height:14px}.key{display:inline-block;width:12px;height:12px;margin:0 4px 0 12px}\
figure{display:inline-block;margin:4px;font-size:12px;text-align:center}\
img{image-rendering:pixelated}";

/// Stage colours, in [`STAGES`] order then `other`.
const COLOURS: [&str; 18] = [
    "#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f", "#edc948", "#b07aa1", "#ff9da7",
    "#9c755f", "#bab0ac", "#17becf", "#bcbd22", "#1f77b4", "#aec7e8", "#ff7f0e", "#2ca02c",
    "#d62728", "#7f7f7f",
];

/// The whole document.
pub fn report(input: &ReportInput) -> Result<String, String> {
    let suite = input.suite;
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <title>epigraph bench: {}</title><style>{STYLE}</style></head><body>\n\
         <h1>epigraph bench --suite {}</h1>\n",
        esc(&suite.name),
        esc(&suite.name)
    );
    html.push_str(&summary_section(input));
    html.push_str(&runs_section(input.rows, input.env.clock));
    html.push_str(&paths_section(input.rows, input.env.clock));
    html.push_str(&charts_section(input.charts)?);
    if !suite.light_counts.is_empty() {
        html.push_str(&lights_section(input.rows, input.env, input.light_charts)?);
    }
    html.push_str(&stages_section(input.rows, input.env.clock));
    html.push_str(&memory_section(input.rows, &suite.budgets));
    html.push_str(&stability_section(
        suite.stability.as_ref(),
        input.stability,
    ));
    html.push_str(&images_section(input)?);
    html.push_str("</body></html>\n");
    Ok(html)
}

fn summary_section(input: &ReportInput) -> String {
    let (suite, env) = (input.suite, input.env);
    let mut items = vec![("suite file", suite.file.display().to_string())];
    items.extend(provenance(env));
    items.extend([
        ("runs", input.runs.len().to_string()),
        ("light counts", light_counts_text(&suite.light_counts)),
        ("this invocation", format!("{:.1} s", input.seconds)),
    ]);
    for g in &suite.groups {
        items.push((
            "size",
            format!(
                "{}x{}: {} frames after {} warm-up; ground truth brute force, {}^2 shadow map, {} step(s) a texel, ray-cast scene passes (rasterised for scenes with meshes)",
                g.size[0], g.size[1], g.frames, g.warmup, g.truth_shadow, g.truth_substeps
            ),
        ));
    }
    let rows: Vec<Vec<String>> = items
        .into_iter()
        .map(|(k, v)| vec![left(k), left(&v)])
        .collect();
    section("summary", "Where and how it ran", &table(&[], &rows))
}

/// Where and how a report's runs ran: adapter, driver, clock, uniform binding, git commit,
/// date and command line, as the summaries list them.
pub fn provenance(env: &BenchEnv) -> [(&'static str, String); 7] {
    [
        ("adapter", env.adapter.clone()),
        ("driver", env.driver.clone()),
        ("clock", clock_text(env.clock).to_owned()),
        ("uniform binding", env.uniform_binding.clone()),
        ("git commit", git_commit()),
        ("date (UTC)", utc_now()),
        ("command line", command_line()),
    ]
}

/// A suite's light counts, or what runs without them.
fn light_counts_text(counts: &[usize]) -> String {
    match counts.is_empty() {
        true => "every scene with all its lights".to_owned(),
        false => {
            let counts: Vec<String> = counts.iter().map(usize::to_string).collect();
            format!("each scene with its first {} lights", counts.join(", "))
        }
    }
}

fn clock_text(clock: Clock) -> &'static str {
    match clock {
        Clock::Timestamps => "timestamps (GPU timestamps around each pass of whole frames)",
        Clock::Isolated => "isolated (each pass submitted and waited for alone, wall clock)",
    }
}

fn runs_section(rows: &[BenchRow], clock: Clock) -> String {
    let head = head(&[
        "frame ms",
        "x bf",
        "wall ms",
        "x bf",
        "scattering ms",
        "x bf",
        "RMSE",
        "PSNR dB",
        "p99",
        "&gt;1/255",
        "MiB",
    ]);
    let body: Vec<Vec<String>> = rows
        .iter()
        .map(|r| {
            let mut cells = labels(r);
            cells.extend([
                ms(frame_time(r, clock)),
                times(r.time_vs_brute_force),
                ms(Some(r.wall_ms)),
                times(Some(r.wall_vs_brute_force)),
                ms(r.scatter_ms),
                times(r.scatter_vs_brute_force),
                format!("{:.3e}", r.error.rmse),
                format!("{:.2}", r.error.psnr_db),
                format!("{:.4}", r.error.p99),
                format!("{:.4}", r.error.frac_over),
                mib(r.bytes),
            ]);
            cells
        })
        .collect();
    let note = "<p>Times are medians per frame; x bf is the time over the brute force's of \
                the same scene, profile, size and scene path; the error is against the \
                scene's ground truth (RMSE of linear radiance, the rest on tone-mapped values).</p>";
    section(
        "runs",
        "Every run",
        &format!("{note}{}", table(&head, &body)),
    )
}

/// A row's frame time under the clock: GPU timestamps, else the frame's wall clock.
fn frame_time(r: &BenchRow, clock: Clock) -> Option<f64> {
    match clock {
        Clock::Timestamps => r.frame_ms.or(Some(r.wall_ms)),
        Clock::Isolated => Some(r.wall_ms),
    }
}

/// Whole-frame and scattering-only time and speed-up per scene path, side by side.
fn paths_section(rows: &[BenchRow], clock: Clock) -> String {
    let key = |r: &BenchRow| {
        let size = [r.width, r.height];
        (
            r.scene.clone(),
            r.lights,
            size,
            r.profile.clone(),
            r.variant.clone(),
        )
    };
    let mut keys = Vec::new();
    for r in rows {
        if !keys.contains(&key(r)) {
            keys.push(key(r));
        }
    }
    let paths = ["raster", "raycast"];
    let mut head = vec!["scene", "lights", "size", "profile", "variant"];
    for frame in ["raster frame ms", "raycast frame ms"] {
        head.extend([frame, "speed-up", "scattering ms", "speed-up"]);
    }
    let body: Vec<Vec<String>> = keys
        .iter()
        .map(|k| {
            let (scene, lights, [w, h], profile, variant) = k;
            let mut cells: Vec<String> = [
                scene,
                &lights.to_string(),
                &format!("{w}x{h}"),
                profile,
                variant,
            ]
            .map(|s| left(s))
            .to_vec();
            for p in paths {
                let row = rows.iter().find(|r| key(r) == *k && r.scene_path == p);
                let speed_up = |ratio: Option<f64>| times(ratio.map(|x| 1.0 / x));
                cells.extend(match row {
                    Some(r) => [
                        ms(frame_time(r, clock)),
                        speed_up(time_ratio(r, clock)),
                        ms(r.scatter_ms),
                        speed_up(r.scatter_vs_brute_force),
                    ],
                    None => ["-", "-", "-", "-"].map(String::from),
                });
            }
            cells
        })
        .collect();
    let note = "<p>The scene passes draw the analytic primitives as tessellated meshes \
                (<code>raster</code>, an engine's case) or ray-cast them (<code>raycast</code>, \
                the reference's). Speed-up is the brute force's time (same scene path) over \
                the variant's: whole frame (ms per frame), then the scattering stages alone \
                (the frame without the scene passes, point-light table and tonemap).</p>";
    section(
        "scene-paths",
        "Scene paths: raster against ray-cast",
        &format!("{note}{}", table(&head, &body)),
    )
}

/// The whole-frame ratio to brute force under the clock.
pub fn time_ratio(r: &BenchRow, clock: Clock) -> Option<f64> {
    match (clock, r.time_vs_brute_force) {
        (Clock::Timestamps, Some(t)) => Some(t),
        _ => Some(r.wall_vs_brute_force),
    }
}

fn charts_section(charts: &[Chart]) -> Result<String, String> {
    let mut body = String::from(
        "<p>RMSE against frame time on logarithmic axes, one point per variant and profile \
         (circle brute force, triangle epipolar, square froxel, cross march), the Pareto \
         front per scene drawn and ringed.</p>",
    );
    body.push_str(&chart_figures(charts)?);
    Ok(section("speed-accuracy", "Speed against accuracy", &body))
}

/// Each chart as a figure, 1000 pixels wide, its PNG inline, its title the caption.
pub fn chart_figures(charts: &[Chart]) -> Result<String, String> {
    let mut html = String::new();
    for chart in charts {
        let _ = write!(
            html,
            "<figure><img alt=\"{0}\" width=\"1000\" src=\"{1}\"><figcaption>{0}</figcaption></figure>",
            esc(&chart.title),
            png_data_uri(&chart.file)?
        );
    }
    Ok(html)
}

/// One bar per run, its stages' times as segments, scaled to the slowest run of its size.
fn stages_section(rows: &[BenchRow], clock: Clock) -> String {
    let stage_names: Vec<&str> = STAGES.iter().copied().chain(["other"]).collect();
    let colour = |stage: &str| {
        let i = stage_names.iter().position(|s| *s == stage).unwrap_or(0);
        COLOURS[i % COLOURS.len()]
    };
    let total = |r: &BenchRow| -> f64 { r.stages.iter().filter_map(|s| clock.stage_ms(s)).sum() };
    let mut body = String::from("<p>");
    for stage in &stage_names {
        let _ = write!(
            body,
            "<span class=\"key\" style=\"background:{}\"></span>{}",
            colour(stage),
            esc(stage)
        );
    }
    body.push_str("</p>");
    let head = head(&["stage ms", "stages"]);
    let lines: Vec<Vec<String>> = rows
        .iter()
        .map(|r| {
            let widest = rows
                .iter()
                .filter(|o| (o.width, o.height) == (r.width, r.height))
                .map(total)
                .fold(1e-9, f64::max);
            let mut bar = String::from("<div class=\"bar\">");
            for s in &r.stages {
                let ms = clock.stage_ms(s).unwrap_or(0.0);
                let _ = write!(
                    bar,
                    "<div style=\"width:{:.2}%;background:{}\" title=\"{}: {ms:.3} ms\"></div>",
                    100.0 * ms / widest,
                    colour(&s.stage),
                    esc(&s.stage)
                );
            }
            bar.push_str("</div>");
            let mut cells = labels(r);
            cells.extend([format!("{:.3}", total(r)), left_html(&bar)]);
            cells
        })
        .collect();
    body.push_str(&table(&head, &lines));
    section("stages", "Time per stage", &body)
}
