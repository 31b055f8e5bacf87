//! The outdoor bench's chart (plotters, bitmap backend), two panels: on the left the whole
//! algorithm's time (log) against PSNR, one line per size through its profiles (trees filled,
//! no trees hollow), the brute force's time marked per size; on the right the min/max trees'
//! three speed-ups per size and profile, each beside the chapter's GTX 680 figure for the
//! same quality. The chapter's published figures live here too: the CSV and the console
//! table set them beside ours as well.

use super::bench_charts::{ensure_font, short, text_err};
use super::bench_outdoor::{OutdoorRow, CLOCK};
use super::output::write_atomically;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Width and height of the whole chart.
pub const SIZE: (u32, u32) = (1800, 700);

type Area<'a> = DrawingArea<BitMapBackend<'a>, Shift>;

/// The chapter's figures for one of its profiles.
#[derive(Debug, Clone, Copy)]
pub struct Chapter {
    /// The GPU the row was measured on.
    pub gpu: &'static str,
    /// The whole algorithm, ms.
    pub ms: f64,
    /// The brute force at that size and GPU, ms.
    pub brute_ms: f64,
    /// Speed-up against the brute force (as published for high quality, else computed).
    pub speedup: f64,
    /// The trees' speed-ups: ray march, ray march + tree build, whole (GTX 680 rows only).
    pub trees: Option<[f64; 3]>,
}

/// The chapter's figures for `profile`, `None` for a profile not from its table.
pub fn chapter(profile: &str) -> Option<Chapter> {
    const GTX: (&str, f64) = ("GTX 680", 304.0);
    const HD: (&str, f64) = ("Intel HD 5000", 209.6);
    let (gpu, ms, speedup, trees) = match profile {
        "outdoor_high_quality" => (GTX, 9.14, Some(33.0), Some([8.6, 5.3, 3.8])),
        "outdoor_balanced" => (GTX, 3.45, None, Some([3.6, 2.5, 1.5])),
        "outdoor_high_performance" => (GTX, 2.73, None, Some([2.7, 1.8, 1.3])),
        "outdoor_hd_high_quality" => (HD, 23.6, Some(8.8), None),
        "outdoor_hd_balanced" => (HD, 10.35, None, None),
        "outdoor_hd_high_performance" => (HD, 6.19, None, None),
        _ => return None,
    };
    Some(Chapter {
        gpu: gpu.0,
        ms,
        brute_ms: gpu.1,
        speedup: speedup.unwrap_or(gpu.1 / ms),
        trees,
    })
}

/// The chapter's quality level of a profile (`high_quality`, `balanced`, `high_performance`).
pub fn quality(profile: &str) -> &str {
    let rest = profile.strip_prefix("outdoor_").unwrap_or(profile);
    rest.strip_prefix("hd_").unwrap_or(rest)
}

/// Writes the chart of `rows` to `path`.
pub fn write_outdoor_chart(rows: &[OutdoorRow], path: &Path) -> Result<(), String> {
    write_atomically(path, |tmp| draw(rows, tmp))
}

fn draw(rows: &[OutdoorRow], path: &Path) -> Result<(), String> {
    ensure_font()?;
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(text_err)?;
    let (left, right) = root.split_horizontally(SIZE.0 * 4 / 9);
    time_against_psnr(rows, &left)?;
    tree_speedups(rows, &right)?;
    root.present().map_err(text_err)
}

/// The sizes of `rows`, in order, once each.
fn sizes(rows: &[OutdoorRow]) -> Vec<[u32; 2]> {
    let mut sizes: Vec<[u32; 2]> = Vec::new();
    for r in rows {
        if !sizes.contains(&r.size) {
            sizes.push(r.size);
        }
    }
    sizes
}

/// A short name of a profile on the chart: its quality level, `hd` kept.
fn short_profile(profile: &str) -> String {
    let level = match quality(profile) {
        "high_quality" => "HQ",
        "balanced" => "bal.",
        "high_performance" => "HP",
        other => other,
    };
    match profile.starts_with("outdoor_hd_") {
        true => format!("hd {level}"),
        false => level.to_owned(),
    }
}

fn time_against_psnr(rows: &[OutdoorRow], area: &Area<'_>) -> Result<(), String> {
    let times = rows
        .iter()
        .flat_map(|r| [r.trees.whole_ms, r.no_trees.whole_ms, r.brute_ms]);
    let (t_min, t_max) = times.fold((f64::MAX, 1e-6f64), |(lo, hi), t| (lo.min(t), hi.max(t)));
    let psnrs = rows
        .iter()
        .flat_map(|r| [r.psnr_db, r.psnr_no_trees_db])
        .filter(|p| p.is_finite());
    let (p_min, p_max) = psnrs.fold((f64::MAX, f64::MIN), |(lo, hi), p| (lo.min(p), hi.max(p)));
    let (p_min, p_max) = match p_min <= p_max {
        true => (p_min - 3.0, p_max + 3.0),
        false => (0.0, 60.0),
    };
    let mut chart = ChartBuilder::on(area)
        .caption(
            "outdoor shafts: PSNR against time (brute force = reference)",
            ("sans-serif", 22),
        )
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(
            (t_min.max(1e-3) * 0.6..t_max * 1.6).log_scale(),
            p_min..p_max,
        )
        .map_err(text_err)?;
    chart
        .configure_mesh()
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 16))
        .x_label_formatter(&|v| short(*v))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .x_desc(format!("ms per frame, every outdoor pass ({CLOCK}, log)"))
        .y_desc("PSNR against the brute force, dB (tone-mapped)")
        .draw()
        .map_err(text_err)?;
    for (k, size) in sizes(rows).into_iter().enumerate() {
        let color = Palette99::pick(k).to_rgba();
        let of_size: Vec<&OutdoorRow> = rows.iter().filter(|r| r.size == size).collect();
        let with_trees: Vec<(f64, f64)> = of_size
            .iter()
            .map(|r| (r.trees.whole_ms, r.psnr_db))
            .collect();
        chart
            .draw_series(LineSeries::new(with_trees.clone(), color.stroke_width(2)))
            .map_err(text_err)?
            .label(format!("{}x{}: min/max trees", size[0], size[1]))
            .legend(move |(x, y)| Circle::new((x + 9, y), 5, color.filled()));
        chart
            .draw_series(of_size.iter().zip(&with_trees).map(|(r, &p)| {
                EmptyElement::at(p)
                    + Circle::new((0, 0), 5, color.filled())
                    + Text::new(short_profile(&r.profile), (8, -16), ("sans-serif", 14))
            }))
            .map_err(text_err)?;
        chart
            .draw_series(of_size.iter().map(|r| {
                Circle::new(
                    (r.no_trees.whole_ms, r.psnr_no_trees_db),
                    5,
                    color.stroke_width(2),
                )
            }))
            .map_err(text_err)?
            .label(format!("{}x{}: no trees", size[0], size[1]))
            .legend(move |(x, y)| Circle::new((x + 9, y), 5, color.stroke_width(2)));
        let brute = of_size.first().map_or(0.0, |r| r.brute_ms);
        chart
            .draw_series(DashedLineSeries::new(
                [(brute, p_min), (brute, p_max)],
                8,
                5,
                color.stroke_width(2),
            ))
            .map_err(text_err)?
            .label(format!(
                "{}x{}: brute force, {} ms",
                size[0],
                size[1],
                short(brute)
            ))
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], color.stroke_width(2)));
    }
    legend(&mut chart)
}

/// The three speed-ups' names, as the chapter's table heads them.
const SPEEDUPS: [&str; 3] = ["ray march", "ray march + tree build", "whole algorithm"];

fn tree_speedups(rows: &[OutdoorRow], area: &Area<'_>) -> Result<(), String> {
    let ours: Vec<[f64; 3]> = rows.iter().map(OutdoorRow::tree_speedups).collect();
    // The chapter measured the trees on the GTX 680 alone: every row beside that figure of
    // its quality level.
    let theirs: Vec<Option<[f64; 3]>> = rows
        .iter()
        .map(|r| chapter(&format!("outdoor_{}", quality(&r.profile))).and_then(|c| c.trees))
        .collect();
    let y_max = ours
        .iter()
        .chain(theirs.iter().flatten())
        .flatten()
        .filter(|v| v.is_finite())
        .fold(1.0f64, |m, &v| m.max(v))
        * 1.55;
    let labels: Vec<String> = rows
        .iter()
        .map(|r| format!("{}x{} {}", r.size[0], r.size[1], short_profile(&r.profile)))
        .collect();
    let n = rows.len().max(1);
    let mut chart = ChartBuilder::on(area)
        .caption(
            "min/max trees' speed-up (no trees / trees): ours solid, the chapter's GTX 680 light",
            ("sans-serif", 22),
        )
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(56)
        .build_cartesian_2d(-0.5f64..(n as f64 - 0.5), 0f64..y_max)
        .map_err(text_err)?;
    chart
        .configure_mesh()
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 16))
        .disable_x_mesh()
        .x_labels(n)
        .x_label_formatter(&|x| {
            let i = x.round();
            match (x - i).abs() < 1e-6 && i >= 0.0 {
                true => labels.get(i as usize).cloned().unwrap_or_default(),
                false => String::new(),
            }
        })
        .y_label_formatter(&|v| short(*v))
        .y_desc("speed-up, x")
        .draw()
        .map_err(text_err)?;
    // Six bars a group: ours then the chapter's, per speed-up.
    let width = 0.8 / 6.0;
    for (k, name) in SPEEDUPS.iter().enumerate() {
        let color = Palette99::pick(k + 3).to_rgba();
        let bar = |i: usize, slot: usize, v: f64, style: ShapeStyle| {
            let x = i as f64 - 0.4 + width * slot as f64;
            Rectangle::new([(x + 0.01, 0.0), (x + width - 0.01, v)], style)
        };
        chart
            .draw_series(
                ours.iter()
                    .enumerate()
                    .filter(|(_, s)| s[k].is_finite())
                    .map(|(i, s)| bar(i, 2 * k, s[k], color.filled())),
            )
            .map_err(text_err)?
            .label(format!("{name} (ours)"))
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], color.filled()));
        let light = color.mix(0.35);
        chart
            .draw_series(
                theirs
                    .iter()
                    .enumerate()
                    .filter_map(|(i, t)| Some(bar(i, 2 * k + 1, t.as_ref()?[k], light.filled()))),
            )
            .map_err(text_err)?
            .label(format!("{name} (chapter, GTX 680)"))
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], light.filled()));
    }
    chart
        .draw_series(std::iter::once(PathElement::new(
            [(-0.5, 1.0), (n as f64 - 0.5, 1.0)],
            BLACK.stroke_width(1),
        )))
        .map_err(text_err)?;
    legend(&mut chart)
}

/// A panel's legend: upper right, boxed.
fn legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
) -> Result<(), String> {
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 15))
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE)
        .border_style(BLACK)
        .draw()
        .map_err(text_err)
}
