//! The bench charts (plotters, bitmap backend): error against time with the Pareto front, and
//! stacked per-stage time per run, each labelled with the clock it shows.

use super::bench_measure::Clock;
use super::bench_report::BenchRow;
use epigraph_frame::stages::STAGES;
use plotters::prelude::*;
use plotters::style::register_font;
use std::path::Path;
use std::sync::OnceLock;

/// Where a TrueType font for chart text is looked for (`EPIGRAPH_FONT` first).
const FONT_FILES: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
];

/// Registers a system font as plotters' "sans-serif" once; the error says what to install.
pub fn ensure_font() -> Result<(), String> {
    static FONT: OnceLock<Result<(), String>> = OnceLock::new();
    FONT.get_or_init(|| {
        let candidates = std::env::var("EPIGRAPH_FONT")
            .into_iter()
            .chain(FONT_FILES.iter().map(|s| s.to_string()));
        for path in candidates {
            if let Ok(bytes) = std::fs::read(&path) {
                let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                return register_font("sans-serif", FontStyle::Normal, bytes)
                    .map_err(|_| format!("{path}: not a TrueType font"));
            }
        }
        Err(format!(
            "charts need a TrueType font: install fonts-dejavu-core or set EPIGRAPH_FONT (looked in {})",
            FONT_FILES.join(", ")
        ))
    })
    .clone()
}

/// Indices of the points not beaten on both time and error by another, by increasing time.
pub fn pareto_front(points: &[(f64, f64)]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(|&a, &b| {
        points[a]
            .0
            .total_cmp(&points[b].0)
            .then(points[a].1.total_cmp(&points[b].1))
    });
    let mut front = Vec::new();
    let mut best = f64::INFINITY;
    for i in order {
        if points[i].1 < best {
            best = points[i].1;
            front.push(i);
        }
    }
    front
}

/// A plotters error as the charts report it.
pub fn text_err(e: impl std::fmt::Display) -> String {
    format!("chart: {e}")
}

/// The frame time a chart shows: its value per row, the caption and the axis label.
pub struct FrameTime {
    /// A row's frame time under the clock.
    pub of: fn(&BenchRow) -> Option<f64>,
    /// The speed-against-accuracy chart's caption.
    pub caption: &'static str,
    /// The time axis' label, naming the clock.
    pub axis: &'static str,
}

/// GPU timestamps where the clock is `timestamps` and some row has them, else wall clock.
pub fn frame_time(rows: &[BenchRow], clock: Clock) -> FrameTime {
    if clock == Clock::Timestamps && rows.iter().any(|r| r.frame_ms.is_some()) {
        return FrameTime {
            of: |r| r.frame_ms,
            caption: "error against GPU time (timestamps; Pareto front per scene)",
            axis: "median GPU ms per frame (timestamps)",
        };
    }
    let (caption, axis) = match clock {
        Clock::Isolated => (
            "error against wall-clock time (passes run alone; Pareto front per scene)",
            "median wall-clock ms per frame (sum of the passes run alone)",
        ),
        Clock::Timestamps => (
            "error against wall-clock time (no timestamps; Pareto front per scene)",
            "median wall-clock ms per frame (submit to completion)",
        ),
    };
    FrameTime {
        of: |r| Some(r.wall_ms),
        caption,
        axis,
    }
}

/// Frame time against RMSE on logarithmic axes, one point per row (its marker says the
/// method: circle brute force, triangle epipolar, square froxel, cross march), one colour and
/// Pareto front per scene, the front's points ringed. Rows without error (the ground truth
/// itself) have no place on a log axis and are left out.
pub fn speed_accuracy_chart(rows: &[BenchRow], clock: Clock, path: &Path) -> Result<(), String> {
    ensure_font()?;
    let time = frame_time(rows, clock);
    let timed: Vec<&BenchRow> = rows
        .iter()
        .filter(|r| (time.of)(r).is_some_and(|t| t > 0.0) && r.error.rmse > 0.0)
        .collect();
    let times = timed.iter().filter_map(|r| (time.of)(r));
    let (x_min, x_max) = log_range(times);
    let (y_min, y_max) = log_range(timed.iter().map(|r| r.error.rmse));
    let root = BitMapBackend::new(path, (1000, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(text_err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(time.caption, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(80)
        .build_cartesian_2d((x_min..x_max).log_scale(), (y_min..y_max).log_scale())
        .map_err(text_err)?;
    chart
        .configure_mesh()
        .x_label_formatter(&|v| short(*v))
        .y_label_formatter(&|v| short(*v))
        .x_desc(format!("{} (log)", time.axis))
        .y_desc("RMSE against the ground truth (linear radiance, log)")
        .draw()
        .map_err(text_err)?;
    let mut scenes: Vec<&str> = timed.iter().map(|r| r.scene.as_str()).collect();
    scenes.dedup();
    for (k, scene) in scenes.iter().enumerate() {
        let color = Palette99::pick(k).to_rgba();
        let of_scene: Vec<&&BenchRow> = timed.iter().filter(|r| r.scene == *scene).collect();
        let points: Vec<(f64, f64)> = of_scene
            .iter()
            .map(|r| ((time.of)(r).unwrap_or(0.0), r.error.rmse))
            .collect();
        let front: Vec<(f64, f64)> = pareto_front(&points)
            .into_iter()
            .map(|i| points[i])
            .collect();
        chart
            .draw_series(LineSeries::new(front.clone(), color.stroke_width(2)))
            .map_err(text_err)?
            .label(format!("{scene} (Pareto front)"))
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], color.stroke_width(2)));
        chart
            .draw_series(
                front
                    .iter()
                    .map(|&p| Circle::new(p, 9, color.stroke_width(2))),
            )
            .map_err(text_err)?;
        for (r, &p) in of_scene.iter().zip(&points) {
            draw_marker(&mut chart, method_of(&r.variant), p, color)?;
        }
        chart
            .draw_series(
                of_scene
                    .iter()
                    .zip(&points)
                    .enumerate()
                    .map(|(i, (r, &p))| {
                        // Alternate above and below the point: neighbours often share a time.
                        let dy = if i % 2 == 0 { -16 } else { 4 };
                        EmptyElement::at(p)
                            + Text::new(
                                format!("{} / {}", r.variant, r.profile),
                                (6, dy),
                                ("sans-serif", 13),
                            )
                    }),
            )
            .map_err(text_err)?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE)
        .border_style(BLACK)
        .draw()
        .map_err(text_err)?;
    root.present().map_err(text_err)
}

/// A logarithmic axis range around positive values, a little wider than they span.
fn log_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, 0.0f64), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() || hi <= 0.0 {
        return (1e-3, 1.0);
    }
    let (lo, hi) = (lo / 1.5, hi * 1.5);
    // Within one decade a log axis has no labelled tick: take the whole decade.
    let decade = lo.log10().floor();
    match hi.log10().floor() == decade {
        true => (10f64.powf(decade), 10f64.powf(decade + 1.0)),
        false => (lo, hi),
    }
}

/// An axis label: two significant digits, trailing zeros dropped (`0.002`, `0.01`, `1000`),
/// so ticks a rounding error apart read the same.
pub fn short(v: f64) -> String {
    if v <= 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let decimals = (1 - v.log10().floor() as i32).max(0) as usize;
    let text = format!("{v:.decimals$}");
    match text.contains('.') {
        true => text.trim_end_matches('0').trim_end_matches('.').to_owned(),
        false => text,
    }
}

/// The method a variant name belongs to, for its marker.
pub fn method_of(variant: &str) -> &'static str {
    ["brute_force", "epipolar", "froxel", "march"]
        .into_iter()
        .find(|m| variant.starts_with(m))
        .unwrap_or("other")
}

/// A chart of f64 values on both axes (logarithmic or linear).
type Chart2d<'a, X, Y> = ChartContext<'a, BitMapBackend<'a>, Cartesian2d<X, Y>>;

/// The method's marker at `p`: circle brute force, triangle epipolar, square froxel, cross
/// march.
pub fn draw_marker<X, Y>(
    chart: &mut Chart2d<'_, X, Y>,
    method: &str,
    p: (f64, f64),
    color: RGBAColor,
) -> Result<(), String>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let style = color.filled();
    match method {
        "epipolar" => chart.draw_series([TriangleMarker::new(p, 6, style)]),
        "froxel" => chart.draw_series(std::iter::once(
            EmptyElement::at(p) + Rectangle::new([(-5, -5), (5, 5)], style),
        )),
        "march" => chart.draw_series([Cross::new(p, 6, color.stroke_width(2))]),
        _ => chart.draw_series([Circle::new(p, 5, style)]),
    }
    .map(|_| ())
    .map_err(text_err)
}

/// One horizontal bar per row (scene / profile / variant), split into its stages' times
/// under the clock.
pub fn stages_chart(rows: &[BenchRow], clock: Clock, path: &Path) -> Result<(), String> {
    ensure_font()?;
    let labels: Vec<String> = rows
        .iter()
        .map(|r| format!("{} / {} / {}", r.scene, r.profile, r.variant))
        .collect();
    let totals = rows.iter().map(|r| {
        r.stages
            .iter()
            .filter_map(|s| clock.stage_ms(s))
            .sum::<f64>()
    });
    let x_max = totals.fold(1e-3, f64::max) * 1.1;
    let n = rows.len().max(1);
    let (caption, axis) = match clock {
        Clock::Timestamps => ("median GPU time per stage (timestamps)", "GPU ms"),
        Clock::Isolated => (
            "median wall-clock time per stage (passes run alone)",
            "wall-clock ms",
        ),
    };
    let height = (120 + 34 * n) as u32;
    let root = BitMapBackend::new(path, (1200, height)).into_drawing_area();
    root.fill(&WHITE).map_err(text_err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(380)
        .build_cartesian_2d(0f64..x_max, -0.5f64..(n as f64 - 0.5))
        .map_err(text_err)?;
    chart
        .configure_mesh()
        .disable_y_mesh()
        .y_labels(n)
        .y_label_formatter(&|y| {
            let i = y.round();
            if (y - i).abs() < 1e-6 && i >= 0.0 {
                labels.get(i as usize).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        })
        .x_desc(axis)
        .draw()
        .map_err(text_err)?;
    let stages: Vec<&str> = STAGES
        .iter()
        .copied()
        .chain(std::iter::once("other"))
        .collect();
    for (k, stage) in stages.iter().enumerate() {
        let color = Palette99::pick(k).to_rgba();
        let bars: Vec<Rectangle<(f64, f64)>> = rows
            .iter()
            .enumerate()
            .filter_map(|(i, r)| {
                let mut start = 0.0;
                for s in &r.stages {
                    let ms = clock.stage_ms(s).unwrap_or(0.0);
                    if s.stage == *stage {
                        let y = i as f64;
                        return Some(Rectangle::new(
                            [(start, y - 0.35), (start + ms, y + 0.35)],
                            color.filled(),
                        ));
                    }
                    start += ms;
                }
                None
            })
            .collect();
        if bars.is_empty() {
            continue;
        }
        chart
            .draw_series(bars)
            .map_err(text_err)?
            .label(stage.to_string())
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], color.filled()));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .background_style(WHITE)
        .border_style(BLACK)
        .draw()
        .map_err(text_err)?;
    root.present().map_err(text_err)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_axes_hold_a_labelled_decade_and_read_short() {
        // A point whose margins stay within a decade gets the whole decade; one whose
        // margins hold a decade's tick keeps them.
        assert_eq!(log_range([2000.0].into_iter()), (1000.0, 10000.0));
        assert_eq!(log_range([1100.0].into_iter()), (1100.0 / 1.5, 1650.0));
        let (lo, hi) = log_range([0.0009, 0.02].into_iter());
        assert!(
            (lo - 0.0006).abs() < 1e-12 && (hi - 0.03).abs() < 1e-12,
            "{lo} {hi}"
        );
        assert_eq!(log_range(std::iter::empty()), (1e-3, 1.0));
        assert_eq!(short(0.0100000000001), "0.01");
        assert_eq!(short(0.01), "0.01");
        assert_eq!(short(0.002), "0.002");
        assert_eq!(short(0.0025), "0.0025");
        assert_eq!(short(1000.0), "1000");
        assert_eq!(short(2.5), "2.5");
    }

    #[test]
    fn pareto_front_keeps_the_undominated_points_by_time() {
        // (time, error): 1 is beaten by 0 on both; 3 ties 2 on time with more error.
        let points = [
            (1.0, 0.5),
            (2.0, 0.6),
            (3.0, 0.1),
            (3.0, 0.2),
            (0.5, 0.9),
            (4.0, 0.0),
        ];
        assert_eq!(pareto_front(&points), vec![4, 0, 2, 5]);
    }
}
