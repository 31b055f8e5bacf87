//! The overlay's lights: a row per light of the scene (index, kind, colour, whether it casts
//! shadows, whether the frame renders it), the selected one being what the keys, the mouse
//! and a script's `MoveLight` move; and the GPU time of each rendered light's passes.

use crate::history::History;
use crate::lights::swatch;
use crate::live_frame::LiveFrame;
use crate::overlay::Request;
use crate::overlay_charts::stacked_bars;
use egui::{Color32, Ui, Vec2};
use epigraph_scene::params::rendered_lights;

/// One row per light of the scene the frame shows; clicking a row selects its light.
pub fn light_list(ui: &mut Ui, live: &LiveFrame, requests: &mut Vec<Request>) {
    let shown = live.driver.scene();
    let rendered = rendered_lights(shown);
    egui::Grid::new("lights").striped(true).show(ui, |ui| {
        for (k, light) in shown.lights().enumerate() {
            let row = format!("{k} {}", light.kind.name());
            if ui.selectable_label(k == live.selected, row).clicked() {
                requests.push(Request::SelectLight(k));
            }
            let [r, g, b] = swatch(light);
            egui::color_picker::show_color(ui, Color32::from_rgb(r, g, b), Vec2::splat(14.0));
            ui.label(if light.casts_shadows {
                "shadows"
            } else {
                "no shadows"
            });
            if rendered.contains(&k) {
                ui.label("rendered");
            } else {
                ui.weak("not rendered")
                    .on_hover_text("it cannot light the view: the frame leaves it out");
            }
            ui.end_row();
        }
    });
    ui.label(format!(
        "light {} moves (click a row to move another)",
        live.selected
    ));
}

/// Stacked bars of each rendered light's GPU milliseconds over the last frames, named by
/// the scene's light indices; the first rendered light's bar holds the frame's shared
/// passes too.
pub fn light_chart(ui: &mut Ui, history: &History, live: &LiveFrame) {
    let shown = live.driver.scene();
    let names: Vec<String> = rendered_lights(shown)
        .into_iter()
        .map(|k| format!("light {k} {}", shown.light_at(k).kind.name()))
        .collect();
    stacked_bars(ui, "rendered light", &history.lights, &names);
}
