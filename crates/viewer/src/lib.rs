//! `epigraph view`: a window on the frame graph. The frame runs through the embeddable loop
//! ([`epigraph_frame::FrameDriver::encode_frame`] into the window's encoder, stats polled as
//! they arrive) and a blit draws its final image; an egui overlay picks variant, profile,
//! scene, parameters, debug views, the light to move and (for a scene with an atmosphere)
//! the time of day, and charts GPU time (per stage and per light) and memory; the graph,
//! shader, scene and profile files are watched and reloaded as they change, the last good
//! frame running while an edit is broken. A RON script drives headless runs for tests.
//!
//! ```text
//! ViewOptions --run--> window + device --each redraw--> reload changed files, script steps,
//!     input -> camera/light uniforms, encode frame + blit + overlay, present, poll stats
//! ```

#![warn(missing_docs)]

mod app;
mod blit;
mod changes;
pub mod debug_view;
mod display;
mod egui_layer;
pub use epigraph_frame::fly;
mod fonts;
pub mod history;
mod input;
pub mod lights;
pub mod live_frame;
pub mod options;
mod overlay;
mod overlay_charts;
mod overlay_lights;
mod overlay_memory;
mod overlay_params;
mod overlay_sky;
mod present;
pub mod screenshot;
pub mod script;
pub mod settings;
mod steps;
mod texture_readback;
mod viewer;
pub mod watch;

pub use options::ViewOptions;

use winit::event_loop::{ControlFlow, EventLoop};

/// Opens the window and runs until it is closed, or until `--frames` or the script's last
/// step; the error is positioned where a file is at fault.
pub fn run(options: ViewOptions) -> Result<(), String> {
    if let Some(path) = &options.screenshot {
        screenshot::check_png("--screenshot", path)?;
    }
    if options.frames == Some(0) {
        return Err("--frames: expected at least 1".to_owned());
    }
    let steps = match &options.script {
        Some(path) => script::load_script(path)?,
        None => Vec::new(),
    };
    let settings = settings::from_options(&options)?;
    let event_loop = EventLoop::new().map_err(|e| {
        format!(
            "cannot open a window: {e}; without a display run it under a virtual one: \
             `xvfb-run -a epigraph view ...`"
        )
    })?;
    event_loop.set_control_flow(ControlFlow::Poll);
    let mut app = app::App::new(options, settings, steps);
    event_loop
        .run_app(&mut app)
        .map_err(|e| format!("the window's event loop failed: {e}"))?;
    app.outcome
}
