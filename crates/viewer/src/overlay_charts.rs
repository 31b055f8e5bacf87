//! The overlay's drawings: per-stage (and per-light) GPU time as stacked bars over the last
//! frames, and the plan's timeline (each resource's lifetime over the passes, coloured by where it lives).

use crate::history::{stage_names, History, KEPT};
use egui::{Color32, Pos2, Rect, Sense, Stroke, Ui, Vec2};
use epigraph_graph::plan::{Placement, Plan};
use std::collections::VecDeque;

/// Colours by index, distinct enough side by side.
const PALETTE: [Color32; 12] = [
    Color32::from_rgb(230, 159, 0),
    Color32::from_rgb(86, 180, 233),
    Color32::from_rgb(0, 158, 115),
    Color32::from_rgb(240, 228, 66),
    Color32::from_rgb(0, 114, 178),
    Color32::from_rgb(213, 94, 0),
    Color32::from_rgb(204, 121, 167),
    Color32::from_rgb(170, 170, 170),
    Color32::from_rgb(120, 200, 80),
    Color32::from_rgb(200, 60, 60),
    Color32::from_rgb(150, 110, 220),
    Color32::from_rgb(90, 90, 90),
];

fn colour(i: usize) -> Color32 {
    PALETTE[i % PALETTE.len()]
}

/// Stacked bars of GPU milliseconds per stage, one bar per frame, with the stages' legend
/// and the scale's top; a note when the device has no timestamps.
pub fn stage_chart(ui: &mut Ui, history: &History, has_timestamps: bool) {
    if !has_timestamps {
        ui.label("no GPU timestamps on this device");
        return;
    }
    let names: Vec<String> = stage_names().into_iter().map(str::to_owned).collect();
    stacked_bars(ui, "stage", &history.stages, &names);
}

/// Stacked bars of GPU milliseconds, one bar per frame of `frames` (oldest first), one
/// segment per series (`frames[i][s]` in series `s`, named `names[s]`, coloured by index),
/// with the last frame's figures as the legend.
pub fn stacked_bars(ui: &mut Ui, per: &str, frames: &VecDeque<Vec<f64>>, names: &[String]) {
    let top = frames
        .iter()
        .map(|f| f.iter().sum::<f64>())
        .fold(0.0, f64::max)
        .max(1e-3);
    ui.label(format!(
        "GPU ms per {per}, last {KEPT} frames (top {top:.2} ms)"
    ));
    let (response, painter) = ui.allocate_painter(Vec2::new(300.0, 80.0), Sense::hover());
    let rect = response.rect;
    painter.rect_stroke(
        rect,
        0.0,
        Stroke::new(1.0, Color32::GRAY),
        egui::StrokeKind::Inside,
    );
    let width = rect.width() / KEPT as f32;
    for (i, frame) in frames.iter().enumerate() {
        let x = rect.left() + i as f32 * width;
        let mut y = rect.bottom();
        for (s, ms) in frame.iter().enumerate() {
            let h = (*ms / top) as f32 * rect.height();
            if h <= 0.0 {
                continue;
            }
            let bar = Rect::from_min_max(Pos2::new(x, y - h), Pos2::new(x + width, y));
            painter.rect_filled(bar, 0.0, colour(s));
            y -= h;
        }
    }
    let last = frames.back();
    ui.horizontal_wrapped(|ui| {
        for (s, name) in names.iter().enumerate() {
            let ms = last.and_then(|f| f.get(s)).copied().unwrap_or(0.0);
            if ms > 0.0 {
                ui.colored_label(colour(s), format!("{name} {ms:.2}"));
            }
        }
    });
}

/// One row per resource: a bar over the passes it is live in, coloured by its texture slot
/// (the arena grey), with the names on hover.
pub fn timeline(ui: &mut Ui, plan: &Plan) {
    let rows: Vec<_> = plan
        .resources
        .iter()
        .filter(|r| !matches!(r.placement, Placement::Unused))
        .filter_map(|r| r.lifetime.map(|l| (r, l)))
        .collect();
    let passes = plan.passes.len().max(1);
    let row_h = 5.0;
    let size = Vec2::new(300.0, row_h * rows.len().max(1) as f32);
    let (response, painter) = ui.allocate_painter(size, Sense::hover());
    let rect = response.rect;
    let column = rect.width() / passes as f32;
    let mut hovered = None;
    for (i, (resource, life)) in rows.iter().enumerate() {
        let y = rect.top() + i as f32 * row_h;
        let bar = Rect::from_min_max(
            Pos2::new(rect.left() + life.first as f32 * column, y),
            Pos2::new(
                rect.left() + (life.last + 1) as f32 * column,
                y + row_h - 1.0,
            ),
        );
        let fill = match resource.placement {
            Placement::TextureSlot(slot) => colour(slot),
            Placement::Arena(_) => Color32::GRAY,
            _ => Color32::WHITE,
        };
        painter.rect_filled(bar, 0.0, fill);
        if response.hover_pos().is_some_and(|p| bar.contains(p)) {
            hovered = Some(format!(
                "{}: passes {}..{} ({} .. {})",
                resource.name,
                life.first,
                life.last,
                plan.passes.get(life.first).map_or("", |p| p.name.as_str()),
                plan.passes.get(life.last).map_or("", |p| p.name.as_str())
            ));
        }
    }
    ui.label(hovered.unwrap_or_else(|| {
        format!(
            "{} resources over {} passes (hover a bar)",
            rows.len(),
            passes
        )
    }));
}
