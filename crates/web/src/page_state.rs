//! What the page's controls show, as JSON: the pickers' choices, the parameters (what the
//! scene and the variant decide as facts, the others grouped by stage with their declared
//! ranges: [`epigraph_frame::controls::panel`], as the window's overlay shows them), the
//! scene's lights, and the pass timings of the last frames.

use epigraph_frame::controls::{panel, Panel};
use epigraph_frame::settings::Settings;
use epigraph_frame::timing::{frame_median_ms, median, pass_medians};
use epigraph_graph::plan::Plan;
use epigraph_graph::GraphDesc;
use epigraph_resources::FrameStats;
use epigraph_scene::light::Light;
use epigraph_scene::params::rendered_lights;
use epigraph_scene::Scene;
use serde::Serialize;
use std::collections::VecDeque;

/// Frames the timings are medians over.
pub const TIMED_FRAMES: usize = 60;

/// The pickers and the parameter controls.
#[derive(Serialize)]
pub struct Controls {
    adapter: String,
    timestamps: bool,
    screen: [u32; 2],
    scene: String,
    scenes: Vec<String>,
    variant: &'static str,
    variants: Vec<&'static str>,
    profile: Option<String>,
    profiles: Vec<String>,
    /// `facts` (name, label, value, text, by: scene or variant) and `groups` (title,
    /// controls: name, value, min, max, integer).
    #[serde(flatten)]
    params: Panel,
    memory: Memory,
}

/// The plan's memory, in bytes (as `plan` reports it).
#[derive(Serialize)]
pub struct Memory {
    requested: u64,
    allocated: u64,
    peak_live: u64,
    imported: u64,
    passes: usize,
}

impl Memory {
    fn of(plan: &Plan) -> Memory {
        let m = &plan.memory;
        Memory {
            requested: m.requested_bytes,
            allocated: m.allocated_bytes,
            peak_live: m.peak_live_bytes,
            imported: m.imported_bytes,
            passes: plan.passes.len(),
        }
    }
}

impl Controls {
    /// The controls for `settings` with `plan` running and `desc` its graph.
    pub fn new(
        adapter: String,
        timestamps: bool,
        settings: &Settings,
        plan: &Plan,
        desc: Option<&GraphDesc>,
    ) -> Controls {
        let params = desc.map_or_else(Panel::default, |desc| {
            panel(desc, &plan.params, settings.variant)
        });
        Controls {
            adapter,
            timestamps,
            screen: settings.screen,
            scene: settings.scene.display().to_string(),
            scenes: scenes(),
            variant: settings.variant.name,
            variants: epigraph_frame::variant::names(),
            profile: settings.profile.clone(),
            profiles: settings.profile_names(),
            params,
            memory: Memory::of(plan),
        }
    }
}

/// The bundled scene files.
fn scenes() -> Vec<String> {
    epigraph_source::bundled_paths()
        .into_iter()
        .filter(|p| p.starts_with(crate::page_options::SCENE_DIR) && p.ends_with(".ron"))
        .map(str::to_owned)
        .collect()
}

/// A light of the scene, a row of the page's light list.
#[derive(Serialize)]
pub struct LightRow {
    index: usize,
    kind: &'static str,
    /// The radiance over its brightest channel (linear, each 0 to 1).
    color: [f64; 3],
    casts_shadows: bool,
    /// Whether the frame renders it (it can reach the view).
    rendered: bool,
    /// Whether it is the light the keys and a shift-drag move.
    selected: bool,
    /// Its position, or for a directional light the direction it travels.
    at: [f64; 3],
}

/// The rows of `scene`'s lights, light `selected` marked.
pub fn light_rows(scene: &Scene, selected: usize) -> Vec<LightRow> {
    let rendered = rendered_lights(scene);
    scene
        .lights()
        .enumerate()
        .map(|(index, light): (usize, &Light)| {
            let kind = light.kind.name();
            let peak = light.radiance.max_element().max(f64::MIN_POSITIVE);
            LightRow {
                index,
                kind,
                color: (light.radiance / peak).to_array(),
                casts_shadows: light.casts_shadows,
                rendered: rendered.contains(&index),
                selected: index == selected,
                at: light
                    .kind
                    .position()
                    .unwrap_or_else(|| light.kind.axis())
                    .to_array(),
            }
        })
        .collect()
}

/// The per-pass medians of the last frames.
#[derive(Serialize)]
pub struct Timings {
    frames: usize,
    frame_gpu_ms: Option<f64>,
    cpu_record_us: f64,
    passes: Vec<PassTime>,
}

/// One pass's medians.
#[derive(Serialize)]
pub struct PassTime {
    name: String,
    gpu_ms: Option<f64>,
    cpu_record_us: f64,
}

impl Timings {
    /// Medians over `frames`.
    pub fn new(frames: &VecDeque<FrameStats>) -> Timings {
        let list: Vec<FrameStats> = frames.iter().cloned().collect();
        let cpu: Vec<f64> = list.iter().map(|f| f.cpu_record_us).collect();
        Timings {
            frames: list.len(),
            frame_gpu_ms: frame_median_ms(&list),
            cpu_record_us: median(&cpu).unwrap_or(0.0),
            passes: pass_medians(&list)
                .into_iter()
                .map(|p| PassTime {
                    name: p.name,
                    gpu_ms: p.gpu_ms,
                    cpu_record_us: p.cpu_record_us,
                })
                .collect(),
        }
    }
}
