//! The report's `lights` section (charts and table of the figures against light count), in a
//! suite's report.html and in the report.html a plain `bench --light-counts` writes.

use super::bench_charts::frame_time;
use super::bench_html::{chart_figures, provenance, time_ratio, Chart, STYLE};
use super::bench_html_table::{esc, head, labels, left, mib, ms, section, table, times};
use super::bench_lights::{over_fewest, series};
use super::bench_report::{BenchEnv, BenchRow};

/// The charts (one per scene, size and scene path) and one table row per run: frame and
/// scattering time under the clock and over the same series' at its fewest lights, the
/// plan's allocated MiB and the PSNR against the run's own ground truth.
pub fn lights_section(
    rows: &[BenchRow],
    env: &BenchEnv,
    charts: &[Chart],
) -> Result<String, String> {
    let time = frame_time(rows, env.clock);
    let mut body = format!(
        "<p>Each scene runs with its first N lights for every count, each count against its \
         own brute-force reference and ground truth (the brute force with those N lights). \
         Per scene, size and scene path, top to bottom: frame time, the scattering stages' \
         time and the plan's allocated memory against the light count, one line per variant \
         and profile (circle brute force, triangle epipolar, square froxel, cross march). \
         Frame time is the {}; x fewest is a time over the same line's at its fewest lights, \
         x bf the frame time over the brute force's of the same count.</p>",
        esc(time.axis)
    );
    body.push_str(&chart_figures(charts)?);
    let head = head(&[
        "frame ms",
        "x fewest",
        "x bf",
        "scattering ms",
        "x fewest",
        "allocated MiB",
        "PSNR dB",
    ]);
    let mut lines = Vec::new();
    for s in series(rows) {
        let frame = over_fewest(&s, time.of);
        let scattering = over_fewest(&s, |r| r.scatter_ms);
        for ((r, f), sc) in s.rows.iter().zip(frame).zip(scattering) {
            let mut cells = labels(r);
            cells.extend([
                ms((time.of)(r)),
                times(f),
                times(time_ratio(r, env.clock)),
                ms(r.scatter_ms),
                times(sc),
                mib(r.memory.allocated_bytes),
                format!("{:.2}", r.error.psnr_db),
            ]);
            lines.push(cells);
        }
    }
    body.push_str(&table(&head, &lines));
    Ok(section("lights", "Against light count", &body))
}

/// The report.html of a plain `bench --light-counts`: where and how it ran, then
/// [`lights_section`]. Inline CSS, the charts as data URIs.
pub fn lights_report(
    rows: &[BenchRow],
    env: &BenchEnv,
    charts: &[Chart],
    settings: &str,
) -> Result<String, String> {
    let mut items = provenance(env).to_vec();
    items.extend([
        ("settings", settings.to_owned()),
        ("runs", rows.len().to_string()),
    ]);
    let summary: Vec<Vec<String>> = items.iter().map(|(k, v)| vec![left(k), left(v)]).collect();
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <title>epigraph bench: light counts</title><style>{STYLE}</style></head><body>\n\
         <h1>epigraph bench --light-counts</h1>\n{}{}</body></html>\n",
        section("summary", "Where and how it ran", &table(&[], &summary)),
        lights_section(rows, env, charts)?
    ))
}
