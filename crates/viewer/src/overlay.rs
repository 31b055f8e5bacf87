//! The overlay: pickers for variant, profile and scene, the scene's lights (which one moves:
//! `overlay_lights`), the time of day where the scene's medium is an atmosphere
//! (`overlay_sky`), the graph's parameters (what the scene and the variant decide as facts,
//! a control per other parameter within its declared range, grouped by stage:
//! `overlay_params`), the debug views, frame time, the stage and light charts, the memory
//! table and timeline, and the last reload or error. It asks for changes; the viewer applies
//! them.

use crate::debug_view::{DebugView, DEBUG_VIEWS};
use crate::history::History;
use crate::live_frame::{LiveFrame, Reload};
use crate::overlay_charts::{stage_chart, timeline};
use crate::overlay_lights::{light_chart, light_list};
use crate::overlay_memory::memory_table;
use crate::overlay_params::parameters;
use crate::overlay_sky::time_of_day;
use crate::settings::Settings;
use egui::{Color32, Ui};
use epigraph_frame::{Variant, VARIANTS};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// A change the overlay asks for.
#[derive(Debug, Clone, PartialEq)]
pub enum Request {
    /// Render another variant.
    Variant(&'static Variant),
    /// Apply another profile (or none).
    Profile(Option<String>),
    /// Load another scene file.
    Scene(PathBuf),
    /// Set a graph parameter.
    Param(String, f64),
    /// Show a debug view, or the frame.
    DebugView(Option<DebugView>),
    /// Move light k of the scene from now on.
    SelectLight(usize),
    /// Move the sun to this many hours after midnight (a scene with an atmosphere).
    TimeOfDay(f64),
}

/// What the overlay shows besides the frame.
pub struct Status<'a> {
    /// Frame rate and the GPU times.
    pub history: &'a History,
    /// The last reload.
    pub reload: Option<&'a Reload>,
    /// The error the frame is failing with (the last good frame is shown meanwhile).
    pub error: Option<&'a str>,
    /// The debug view shown.
    pub debug_view: Option<DebugView>,
    /// Running the blocking loop.
    pub blocking: bool,
}

/// Values being dragged, kept until released so a slider does not recompile at every step.
#[derive(Debug, Default)]
pub struct Edits {
    pub(crate) values: BTreeMap<String, f64>,
}

/// Draws the overlay and collects what it asks for.
pub fn overlay(
    ctx: &egui::Context,
    settings: &Settings,
    live: &LiveFrame,
    status: &Status<'_>,
    edits: &mut Edits,
) -> Vec<Request> {
    let mut requests = Vec::new();
    egui::Window::new("epigraph")
        .default_pos([8.0, 8.0])
        .default_width(320.0)
        .show(ctx, |ui| {
            summary(ui, settings, live, status);
            pickers(ui, settings, status, &mut requests);
            egui::CollapsingHeader::new("lights")
                .default_open(true)
                .show(ui, |ui| light_list(ui, live, &mut requests));
            if live.driver.scene().atmosphere.is_some() {
                egui::CollapsingHeader::new("sky")
                    .default_open(true)
                    .show(ui, |ui| time_of_day(ui, live, &mut requests));
            }
            egui::CollapsingHeader::new("parameters").show(ui, |ui| {
                egui::ScrollArea::vertical()
                    .max_height(260.0)
                    .show(ui, |ui| {
                        parameters(ui, settings, live, edits, &mut requests);
                    });
            });
            egui::CollapsingHeader::new("GPU time")
                .default_open(true)
                .show(ui, |ui| {
                    stage_chart(ui, status.history, live.gpu.has_timestamps());
                    if live.gpu.has_timestamps() {
                        light_chart(ui, status.history, live);
                    }
                });
            egui::CollapsingHeader::new("memory").show(ui, |ui| {
                memory_table(ui, live.driver.plan(), live.driver.allocated_bytes());
            });
            egui::CollapsingHeader::new("timeline").show(ui, |ui| timeline(ui, live.driver.plan()));
        });
    requests
}

fn summary(ui: &mut Ui, settings: &Settings, live: &LiveFrame, status: &Status<'_>) {
    let [w, h] = live.driver.screen();
    ui.label(format!(
        "{:.1} fps, {:.2} ms/frame ({}), {w}x{h}",
        status.history.fps(),
        status.history.frame_ms,
        if status.blocking {
            "blocking"
        } else {
            "pipelined"
        }
    ));
    ui.label(format!("{} on {}", settings.variant.name, live.gpu));
    if let Some(reload) = status.reload {
        ui.label(format!("reloaded {} in {:.1} ms", reload.what, reload.ms));
    }
    if let Some(error) = status.error {
        ui.colored_label(Color32::from_rgb(255, 110, 110), error);
    }
    ui.label("F1 hides, F12 screenshot; drag looks, WASD/QE fly, wheel speed, arrows/PgUp/PgDn (or shift-drag) move the selected light");
}

fn pickers(ui: &mut Ui, settings: &Settings, status: &Status<'_>, requests: &mut Vec<Request>) {
    egui::ComboBox::from_label("variant")
        .selected_text(settings.variant.name)
        .show_ui(ui, |ui| {
            for v in VARIANTS {
                if ui
                    .selectable_label(v.name == settings.variant.name, v.name)
                    .clicked()
                {
                    requests.push(Request::Variant(v));
                }
            }
        });
    let profile = settings.profile.clone().unwrap_or_else(|| "(none)".into());
    egui::ComboBox::from_label("profile")
        .selected_text(profile)
        .show_ui(ui, |ui| {
            if ui
                .selectable_label(settings.profile.is_none(), "(none)")
                .clicked()
            {
                requests.push(Request::Profile(None));
            }
            for name in settings.profile_names() {
                let on = settings.profile.as_deref() == Some(name.as_str());
                if ui.selectable_label(on, &name).clicked() {
                    requests.push(Request::Profile(Some(name)));
                }
            }
        });
    let scene_name = |p: &PathBuf| {
        p.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    };
    egui::ComboBox::from_label("scene")
        .selected_text(scene_name(&settings.scene))
        .show_ui(ui, |ui| {
            for path in sibling_scenes(&settings.scene) {
                if ui
                    .selectable_label(path == settings.scene, scene_name(&path))
                    .clicked()
                {
                    requests.push(Request::Scene(path));
                }
            }
        });
    ui.horizontal_wrapped(|ui| {
        ui.label("debug view:");
        if ui
            .selectable_label(status.debug_view.is_none(), "frame")
            .clicked()
        {
            requests.push(Request::DebugView(None));
        }
        for view in DEBUG_VIEWS {
            if ui
                .selectable_label(status.debug_view == Some(view), view.name())
                .clicked()
            {
                requests.push(Request::DebugView(Some(view)));
            }
        }
    });
}

/// The `.ron` files beside the scene, sorted.
fn sibling_scenes(scene: &std::path::Path) -> Vec<PathBuf> {
    let dir = scene
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|entries| {
            entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|e| e == "ron"))
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    files
}
