//! The winit application: opens the window on start, routes events to the overlay and the
//! camera, runs a frame per redraw and ends the run after its frames or its script.

use crate::options::ViewOptions;
use crate::script::Step;
use crate::settings::Settings;
use crate::viewer::Viewer;
use std::collections::VecDeque;
use std::sync::Arc;
use std::time::Instant;
use winit::application::ApplicationHandler;
use winit::event::WindowEvent;
use winit::event_loop::ActiveEventLoop;
use winit::window::{Window, WindowId};

/// Frames left out of `--fps-report` at the start: pipelines, caches and the first
/// presents settle there.
const WARM_UP: usize = 10;

/// The application state before and after the window opens.
pub struct App {
    options: ViewOptions,
    settings: Option<Settings>,
    viewer: Option<Viewer>,
    steps: VecDeque<Step>,
    /// Frames after which the run ends, if it does.
    last_frame: Option<usize>,
    /// When the measured frames started, and how many had been presented then.
    measure_from: Option<(Instant, usize)>,
    /// How the run ended.
    pub outcome: Result<(), String>,
}

impl App {
    /// An application that will open a window for `settings`.
    pub fn new(options: ViewOptions, settings: Settings, steps: Vec<Step>) -> App {
        let last_step = steps.iter().map(|s| s.frame).max();
        let last_frame = options.frames.or(last_step);
        App {
            options,
            settings: Some(settings),
            viewer: None,
            steps: steps.into(),
            last_frame,
            measure_from: None,
            outcome: Ok(()),
        }
    }

    fn fail(&mut self, event_loop: &ActiveEventLoop, message: String) {
        self.outcome = Err(message);
        event_loop.exit();
    }

    fn open(&mut self, event_loop: &ActiveEventLoop) -> Result<(), String> {
        let Some(settings) = self.settings.take() else {
            return Ok(());
        };
        let features = crate::viewer::needed_features(&settings)?;
        let [w, h] = settings.screen;
        let attributes = Window::default_attributes()
            .with_title("epigraph view")
            .with_inner_size(winit::dpi::PhysicalSize::new(w, h));
        let window = event_loop
            .create_window(attributes)
            .map_err(|e| format!("cannot open a window: {e}"))?;
        self.viewer = Some(Viewer::new(
            Arc::new(window),
            &self.options,
            settings,
            features,
        )?);
        Ok(())
    }

    /// One redraw: file reloads, due steps, the end of the run, then a frame.
    fn redraw(&mut self, event_loop: &ActiveEventLoop) -> Result<(), String> {
        let Some(viewer) = self.viewer.as_mut() else {
            return Ok(());
        };
        viewer.poll_files();
        viewer.run_steps(&mut self.steps, self.options.overlay)?;
        if self.measure_from.is_none()
            && viewer.frame >= WARM_UP.min(self.last_frame.unwrap_or(0) / 2)
        {
            self.measure_from = Some((Instant::now(), viewer.frame));
        }
        if self.last_frame.is_some_and(|n| viewer.frame >= n) {
            self.finish(event_loop)?;
            return Ok(());
        }
        viewer.tick()
    }

    /// The end of a counted run: the screenshot and the frame rate.
    fn finish(&mut self, event_loop: &ActiveEventLoop) -> Result<(), String> {
        let Some(viewer) = self.viewer.as_mut() else {
            return Ok(());
        };
        viewer
            .live
            .driver
            .finish_frames()
            .map_err(|e| e.to_string())?;
        if self.options.fps_report {
            if let Some((start, from)) = self.measure_from {
                let frames = viewer.frame - from;
                let seconds = start.elapsed().as_secs_f64();
                let [w, h] = viewer.live.driver.screen();
                println!(
                    "fps: {:.2} ({frames} frames in {seconds:.2} s after {from} warm-up, {}, {w}x{h}, {}, profile {})",
                    frames as f64 / seconds.max(1e-9),
                    if viewer.blocking { "blocking" } else { "pipelined" },
                    viewer.live.driver.variant().name,
                    viewer.settings.profile.as_deref().unwrap_or("(none)")
                );
            }
        }
        if let Some(path) = self.options.screenshot.clone() {
            viewer.screenshot(&path, self.options.overlay)?;
        }
        event_loop.exit();
        Ok(())
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if let Err(e) = self.open(event_loop) {
            self.fail(event_loop, e);
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        let Some(viewer) = self.viewer.as_mut() else {
            return;
        };
        let consumed = viewer.overlay_visible && viewer.egui.event(&viewer.window, &event);
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => viewer.resize([size.width, size.height]),
            WindowEvent::RedrawRequested => {
                if let Err(e) = self.redraw(event_loop) {
                    self.fail(event_loop, e);
                }
            }
            other if !consumed => viewer.input.event(&other),
            _ => {}
        }
    }

    fn about_to_wait(&mut self, _: &ActiveEventLoop) {
        if let Some(viewer) = &self.viewer {
            viewer.window.request_redraw();
        }
    }
}
