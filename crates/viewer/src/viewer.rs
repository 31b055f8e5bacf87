//! The running viewer: window, device, frame, overlay and watcher, opened together. What a
//! frame does is in `present.rs`, how changes apply in `changes.rs`, script steps in
//! `steps.rs`.

use crate::blit::Blit;
use crate::debug_view::DebugView;
use crate::display::Display;
use crate::egui_layer::EguiLayer;
use crate::history::History;
use crate::input::Input;
use crate::live_frame::{LiveFrame, Reload};
use crate::options::ViewOptions;
use crate::overlay::Edits;
use crate::settings::Settings;
use crate::watch::{WatchedFiles, Watcher};
use std::collections::VecDeque;
use std::sync::Arc;
use std::time::Instant;
use winit::window::Window;

/// Everything that lives while the window is open.
pub struct Viewer {
    pub(crate) window: Arc<Window>,
    pub(crate) display: Display,
    pub(crate) settings: Settings,
    pub(crate) live: LiveFrame,
    pub(crate) watcher: Watcher,
    pub(crate) blit: Blit,
    pub(crate) egui: EguiLayer,
    pub(crate) input: Input,
    pub(crate) history: History,
    /// Frames presented.
    pub(crate) frame: usize,
    pub(crate) overlay_visible: bool,
    pub(crate) debug_view: Option<DebugView>,
    pub(crate) debug_texture: Option<wgpu::Texture>,
    pub(crate) last_reload: Option<Reload>,
    /// The error the frame fails with, shown until a reload or change succeeds.
    pub(crate) error: Option<String>,
    pub(crate) edits: Edits,
    pub(crate) last_tick: Instant,
    pub(crate) submissions: VecDeque<wgpu::SubmissionIndex>,
    pub(crate) blocking: bool,
    /// The window size last asked for or reported: a size the plan failed at is not
    /// compiled again for every event repeating it.
    pub(crate) window_size: [u32; 2],
    /// The frame graph failed while running; until a reload or change succeeds only the
    /// last good image and the overlay are drawn.
    pub(crate) frame_failed: bool,
    /// Where F12 writes a screenshot: `--screenshot`, else `out/view.png`.
    pub(crate) screenshot_path: std::path::PathBuf,
}

impl Viewer {
    /// Opens the device on the window, builds the frame and starts watching its files.
    /// `features` the plan needs and `wanted` others would like ([`needed_features`]).
    pub fn new(
        window: Arc<Window>,
        options: &ViewOptions,
        settings: Settings,
        (features, wanted): (wgpu::Features, wgpu::Features),
    ) -> Result<Viewer, String> {
        let display = Display::new(window.clone(), features, wanted, options.fps_report)?;
        display.gpu.device.on_uncaptured_error(Arc::new(|e| {
            eprintln!("wgpu: {e}");
        }));
        let live = LiveFrame::new(&display.gpu, &settings)?;
        let screen = settings.screen;
        let watcher = Watcher::new(watched(&settings, &live))?;
        let format = display.config.format;
        let blit = Blit::new(&display.gpu.device, format);
        let egui = EguiLayer::new(&window, &display.gpu.device, format);
        let input = Input::new(crate::fly::initial_speed(&live.camera));
        let viewer = Viewer {
            overlay_visible: options.overlay
                || (options.frames.is_none() && options.script.is_none()),
            window,
            display,
            settings,
            live,
            watcher,
            blit,
            egui,
            input,
            history: History::default(),
            frame: 0,
            debug_view: None,
            debug_texture: None,
            last_reload: None,
            error: None,
            edits: Edits::default(),
            last_tick: Instant::now(),
            submissions: VecDeque::new(),
            blocking: options.blocking,
            window_size: screen,
            frame_failed: false,
            screenshot_path: options
                .screenshot
                .clone()
                .unwrap_or_else(|| "out/view.png".into()),
        };
        viewer.report_plan("start");
        Ok(viewer)
    }

    /// Prints the plan's size and memory after every plan change (tests compare the bytes
    /// with the plan compiled on its own).
    pub(crate) fn report_plan(&self, why: &str) {
        let driver = &self.live.driver;
        let [w, h] = driver.screen();
        eprintln!(
            "plan ({why}): {w}x{h} {} profile {}: allocated {} B (requested {} B, peak live {} B), device {} B",
            driver.variant().name,
            self.settings.profile.as_deref().unwrap_or("(none)"),
            driver.plan().memory.allocated_bytes,
            driver.plan().memory.requested_bytes,
            driver.plan().memory.peak_live_bytes,
            driver.allocated_bytes()
        );
    }
}

/// The features the plan needs, and those every other variant's plan that compiles would
/// like (so a variant switch finds them on the device where the adapter has them); the
/// plan's own errors are positioned. Compiled before the window opens, so that a screen the
/// plan cannot have (too large for any texture) is an error before any window is made.
pub(crate) fn needed_features(
    settings: &Settings,
) -> Result<(wgpu::Features, wgpu::Features), String> {
    let scene = epigraph_scene::load(&settings.scene).map_err(|e| e.to_string())?;
    let needed = settings
        .spec()?
        .compile(&scene)
        .map_err(|e| e.to_string())?
        .features;
    let mut wanted = wgpu::Features::empty();
    for variant in epigraph_frame::VARIANTS {
        let other = Settings {
            variant,
            ..settings.clone()
        };
        if let Ok(plan) = other
            .spec()
            .and_then(|s| s.compile(&scene).map_err(|e| e.to_string()))
        {
            wanted |= plan.features;
        }
    }
    Ok((needed, wanted))
}

/// The files the frame is made of now.
pub(crate) fn watched(settings: &Settings, live: &LiveFrame) -> WatchedFiles {
    WatchedFiles::new(
        &settings.graph,
        live.desc.as_ref(),
        &settings.shaders,
        &settings.scene,
        &settings.profiles,
    )
}
