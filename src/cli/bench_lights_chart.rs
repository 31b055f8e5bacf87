//! The light-count chart (plotters, bitmap backend): for one scene, size and scene path, the
//! frame time, the scattering time and the plan's allocated memory against the number of
//! lights, one line per variant and profile, each panel labelled with the clock it shows.

use super::bench_charts::{draw_marker, ensure_font, frame_time, method_of, short, text_err};
use super::bench_html::Chart;
use super::bench_lights::{chart_groups, rows_of, series};
use super::bench_measure::Clock;
use super::bench_report::BenchRow;
use super::output::write_atomically;
use plotters::prelude::*;
use std::path::Path;

/// Width and height of one panel; the chart stacks three.
pub const PANEL: (u32, u32) = (1000, 420);

/// One chart per scene, size and scene path of `rows`, written into `dir` as
/// `lights_SCENE_WxH_PATH.png`.
pub fn write_light_charts(
    rows: &[BenchRow],
    clock: Clock,
    dir: &Path,
) -> Result<Vec<Chart>, String> {
    let mut charts = Vec::new();
    for group in chart_groups(rows) {
        let (scene, [w, h], path) = group;
        let file = dir.join(format!("lights_{scene}_{w}x{h}_{path}.png"));
        let of = rows_of(rows, group);
        write_atomically(&file, |tmp| light_counts_chart(&of, clock, tmp))?;
        charts.push(Chart {
            title: format!("{scene} at {w}x{h}, {path} scene passes: against light count"),
            file,
        });
    }
    Ok(charts)
}

/// One panel: its caption, its y axis and a row's value.
struct Panel {
    caption: String,
    axis: &'static str,
    of: fn(&BenchRow) -> Option<f64>,
}

/// The rows of one scene, size and scene path as three panels, top to bottom: frame time
/// (GPU timestamps where the clock has them, else the frame's wall clock), the scattering
/// stages' time under the clock, and the plan's allocated MiB, each against the light count,
/// one line per variant and profile (its points the method's markers: circle brute force,
/// triangle epipolar, square froxel, cross march).
pub fn light_counts_chart(rows: &[BenchRow], clock: Clock, path: &Path) -> Result<(), String> {
    ensure_font()?;
    let time = frame_time(rows, clock);
    let place = rows.first().map_or(String::new(), |r| {
        format!("{} at {}x{} ({})", r.scene, r.width, r.height, r.scene_path)
    });
    let scatter_axis = match clock {
        Clock::Timestamps => "scattering stages, median GPU ms (timestamps)",
        Clock::Isolated => "scattering stages, median wall-clock ms (passes run alone)",
    };
    let panels = [
        Panel {
            caption: format!("{place}: frame time against light count"),
            axis: time.axis,
            of: time.of,
        },
        Panel {
            caption: format!("{place}: scattering time against light count"),
            axis: scatter_axis,
            of: |r| r.scatter_ms,
        },
        Panel {
            caption: format!("{place}: memory against light count"),
            axis: "the plan's allocated MiB",
            of: |r| Some(r.memory.allocated_bytes as f64 / f64::from(1u32 << 20)),
        },
    ];
    let root = BitMapBackend::new(path, (PANEL.0, PANEL.1 * 3)).into_drawing_area();
    root.fill(&WHITE).map_err(text_err)?;
    let areas = root.split_evenly((3, 1));
    for (k, (panel, area)) in panels.iter().zip(&areas).enumerate() {
        draw_panel(rows, panel, area, k == 0)?;
    }
    root.present().map_err(text_err)
}

fn draw_panel(
    rows: &[BenchRow],
    panel: &Panel,
    area: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    legend: bool,
) -> Result<(), String> {
    let lines = series(rows);
    let most_lights = rows.iter().map(|r| r.lights).max().unwrap_or(1) as f64;
    let y_max = rows
        .iter()
        .filter_map(|r| (panel.of)(r))
        .fold(1e-3, f64::max)
        * 1.15;
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.caption, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0.5f64..most_lights + 0.5, 0f64..y_max)
        .map_err(text_err)?;
    chart
        .configure_mesh()
        .x_labels(most_lights as usize + 1)
        .x_label_formatter(&|v| match v.fract() == 0.0 && *v >= 1.0 {
            true => format!("{v}"),
            false => String::new(),
        })
        .y_label_formatter(&|v| short(*v))
        .x_desc("lights (the scene's first N)")
        .y_desc(panel.axis)
        .draw()
        .map_err(text_err)?;
    for (k, s) in lines.iter().enumerate() {
        let color = Palette99::pick(k).to_rgba();
        let points: Vec<(f64, f64)> = s
            .rows
            .iter()
            .filter_map(|r| Some((r.lights as f64, (panel.of)(r)?)))
            .collect();
        chart
            .draw_series(LineSeries::new(points.clone(), color.stroke_width(2)))
            .map_err(text_err)?
            .label(s.label())
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], color.stroke_width(2)));
        for p in points {
            draw_marker(&mut chart, method_of(s.variant), p, color)?;
        }
    }
    if legend {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE)
            .border_style(BLACK)
            .draw()
            .map_err(text_err)?;
    }
    Ok(())
}
