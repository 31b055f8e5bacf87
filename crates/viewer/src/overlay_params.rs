//! The overlay's parameters ([`epigraph_frame::controls::panel`], shared with the web page):
//! what the scene and the variant decide as read-only lines, then a collapsible group per
//! stage with a control per parameter within its declared range.

use crate::live_frame::LiveFrame;
use crate::overlay::{Edits, Request};
use crate::settings::Settings;
use egui::Ui;
use epigraph_frame::controls::{panel, Control, DecidedBy, Fact};

/// The facts, then the groups of controls; a control asks for its value once released.
pub(crate) fn parameters(
    ui: &mut Ui,
    settings: &Settings,
    live: &LiveFrame,
    edits: &mut Edits,
    requests: &mut Vec<Request>,
) {
    let Some(desc) = &live.desc else {
        ui.label("the graph file does not load; its parameters return once it does");
        return;
    };
    let plan = live.driver.plan();
    let panel = panel(desc, &plan.params, settings.variant);
    facts(ui, &panel.facts);
    for group in &panel.groups {
        egui::CollapsingHeader::new(&group.title)
            .id_salt(("parameter group", &group.title))
            .default_open(true)
            .show(ui, |ui| {
                egui::Grid::new(("params", &group.title)).show(ui, |ui| {
                    for c in &group.controls {
                        row(ui, c, edits, requests);
                    }
                });
            });
    }
}

/// `the scene decides: point light: yes · ...` and the same for the variant, a wrapped line each.
fn facts(ui: &mut Ui, facts: &[Fact]) {
    for (by, title) in [
        (DecidedBy::Scene, "the scene decides"),
        (DecidedBy::Variant, "the variant decides"),
    ] {
        let lines: Vec<String> = facts
            .iter()
            .filter(|f| f.by == by)
            .map(|f| format!("{}: {}", f.label, f.text))
            .collect();
        if lines.is_empty() {
            continue;
        }
        ui.label(format!("{title}: {}", lines.join(" · ")));
    }
}

/// Name and control of one parameter; the value being dragged is kept in `edits` until
/// released, so a slider does not recompile at every step.
fn row(ui: &mut Ui, c: &Control, edits: &mut Edits, requests: &mut Vec<Request>) {
    let current = c.value;
    let value = edits.values.entry(c.name.clone()).or_insert(current);
    ui.label(&c.name);
    let response = control(ui, c, value);
    ui.end_row();
    let released = response.drag_stopped() || (response.changed() && !response.dragged());
    if released && *value != current {
        requests.push(Request::Param(c.name.clone(), *value));
    }
    if !response.dragged() && !response.has_focus() && !released {
        *value = current;
    }
}

/// A slider where the range has both bounds, a drag value otherwise (clamped to the bound
/// it has); whole numbers where the range says so.
fn control(ui: &mut Ui, c: &Control, value: &mut f64) -> egui::Response {
    match (c.min, c.max) {
        (Some(min), Some(max)) => {
            let mut slider = egui::Slider::new(value, min..=max);
            if c.integer {
                slider = slider.integer();
            }
            ui.add(slider)
        }
        (min, max) => {
            let min = min.unwrap_or(f64::NEG_INFINITY);
            let max = max.unwrap_or(f64::INFINITY);
            let speed = (value.abs() * 0.01).max(if c.integer { 1.0 } else { 0.001 });
            let mut drag = egui::DragValue::new(value).range(min..=max).speed(speed);
            if c.integer {
                drag = drag.fixed_decimals(0);
            }
            ui.add(drag)
        }
    }
}
