//! The sky's speed-against-accuracy chart (plotters, bitmap backend): median relative error
//! against the time a moving view's frame spends on the sky, one line per table profile
//! through its sample counts, the brute force's time marked, log scales on both axes.

use super::bench_charts::{ensure_font, short, text_err};
use super::bench_sky::SkyRow;
use super::output::write_atomically;
use plotters::prelude::*;
use std::path::Path;

/// Writes the chart of `rows` to `path`.
pub fn write_sky_chart(
    rows: &[SkyRow],
    brute_ms: f64,
    size: [u32; 2],
    path: &Path,
) -> Result<(), String> {
    write_atomically(path, |tmp| draw(rows, brute_ms, size, tmp))
}

fn draw(rows: &[SkyRow], brute_ms: f64, size: [u32; 2], path: &Path) -> Result<(), String> {
    ensure_font()?;
    let times = rows.iter().map(|r| r.frame_ms).chain([brute_ms]);
    let (t_min, t_max) = times.fold((f64::MAX, 1e-6f64), |(lo, hi), t| (lo.min(t), hi.max(t)));
    let errors = rows.iter().map(|r| r.median_rel * 100.0);
    let (e_min, e_max) = errors.fold((f64::MAX, 1e-6f64), |(lo, hi), e| (lo.min(e), hi.max(e)));
    let root = BitMapBackend::new(path, (1000, 640)).into_drawing_area();
    root.fill(&WHITE).map_err(text_err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!(
                "sky at {}x{}: error against time (tables vs brute force)",
                size[0], size[1]
            ),
            ("sans-serif", 22),
        )
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(76)
        .build_cartesian_2d(
            (t_min.max(1e-3) * 0.7..t_max * 1.4).log_scale(),
            (e_min.max(1e-4) * 0.7..e_max * 1.4).log_scale(),
        )
        .map_err(text_err)?;
    chart
        .configure_mesh()
        .x_label_formatter(&|v| short(*v))
        .y_label_formatter(&|v| short(*v))
        .x_desc("ms per frame of a moving view: sky-view + aerial perspective + sky (isolated wall clock)")
        .y_desc("median relative luminance error, % (vs brute force)")
        .draw()
        .map_err(text_err)?;
    let mut profiles: Vec<&str> = rows.iter().map(|r| r.profile.as_str()).collect();
    profiles.dedup();
    for (k, profile) in profiles.iter().enumerate() {
        let color = Palette99::pick(k).to_rgba();
        let points: Vec<(f64, f64, u32)> = rows
            .iter()
            .filter(|r| r.profile == *profile)
            .map(|r| (r.frame_ms, r.median_rel * 100.0, r.samples))
            .collect();
        chart
            .draw_series(LineSeries::new(
                points.iter().map(|p| (p.0, p.1)),
                color.stroke_width(2),
            ))
            .map_err(text_err)?
            .label(*profile)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], color.stroke_width(2)));
        chart
            .draw_series(points.iter().map(|&(t, e, n)| {
                EmptyElement::at((t, e))
                    + Circle::new((0, 0), 4, color.filled())
                    + Text::new(format!("{n}"), (6, -14), ("sans-serif", 14))
            }))
            .map_err(text_err)?;
    }
    chart
        .draw_series(std::iter::once(PathElement::new(
            [(brute_ms, e_min.max(1e-4) * 0.7), (brute_ms, e_max * 1.4)],
            BLACK.stroke_width(1),
        )))
        .map_err(text_err)?
        .label("brute force (the reference) per frame")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], BLACK.stroke_width(1)));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE)
        .border_style(BLACK)
        .draw()
        .map_err(text_err)?;
    root.present().map_err(text_err)
}
