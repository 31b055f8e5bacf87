//! The running viewer: window, device, frame, overlay and watcher, and what one tick does
//! (reload, script steps, input, render, present).

use crate::blit::Blit;
use crate::debug_view::{upload, DebugView};
use crate::display::Display;
use crate::egui_layer::EguiLayer;
use crate::history::History;
use crate::input::Input;
use crate::live_frame::{LiveFrame, Reload};
use crate::options::ViewOptions;
use crate::overlay::{overlay, Edits, Request, Status};
use crate::settings::Settings;
use crate::watch::{WatchedFiles, Watcher};
use epigraph_resources::FRAMES_IN_FLIGHT;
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
    blit: Blit,
    pub(crate) egui: EguiLayer,
    pub(crate) input: Input,
    pub(crate) history: History,
    /// Frames presented.
    pub(crate) frame: usize,
    pub(crate) overlay_visible: bool,
    pub(crate) debug_view: Option<DebugView>,
    debug_texture: Option<wgpu::Texture>,
    pub(crate) last_reload: Option<Reload>,
    /// The error the frame fails with, shown until a reload or change succeeds.
    pub(crate) error: Option<String>,
    edits: Edits,
    last_tick: Instant,
    submissions: VecDeque<wgpu::SubmissionIndex>,
    pub(crate) blocking: bool,
    /// The window size last asked for or reported: a size the plan failed at is not
    /// compiled again for every event repeating it.
    window_size: [u32; 2],
    /// The frame graph failed while running; until a reload or change succeeds only the
    /// last good image and the overlay are drawn.
    frame_failed: bool,
}

impl Viewer {
    /// Opens the device on the window, builds the frame and starts watching its files.
    pub fn new(
        window: Arc<Window>,
        options: &ViewOptions,
        settings: Settings,
    ) -> Result<Viewer, String> {
        let (features, wanted) = needed_features(&settings)?;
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

    /// Applies new settings: compiles the plan for them, keeps them on success and the old
    /// ones (with the error shown) on failure; whether they were kept.
    pub(crate) fn change(&mut self, settings: Settings, why: &str) -> bool {
        let scene_changed = settings.scene != self.settings.scene;
        let start = Instant::now();
        let result = if scene_changed {
            LiveFrame::new(&self.live.gpu, &settings).map(|live| self.live = live)
        } else {
            self.live.recompile(&settings)
        };
        let ms = start.elapsed().as_secs_f64() * 1e3;
        match result {
            Ok(()) => {
                self.settings = settings;
                self.error = None;
                self.frame_failed = false;
                self.last_reload = Some(Reload {
                    what: why.to_owned(),
                    ms,
                    error: None,
                });
                if scene_changed {
                    self.refresh_watch();
                }
                self.report_plan(why);
                true
            }
            Err(e) => {
                eprintln!("{why} failed (keeping the last good frame):\n{e}");
                self.error = Some(e);
                false
            }
        }
    }

    /// Watches the current files again (a subgraph or the scene may have changed).
    fn refresh_watch(&mut self) {
        if let Err(e) = self.watcher.set_files(watched(&self.settings, &self.live)) {
            eprintln!("{e}");
        }
    }

    /// Reloads after file changes, if the watcher reports any.
    pub(crate) fn poll_files(&mut self) {
        if let Some(changes) = self.watcher.poll() {
            self.apply_changes(&changes);
        }
    }

    /// Reloads what `changes` name and reports it.
    pub(crate) fn apply_changes(
        &mut self,
        changes: &std::collections::BTreeSet<crate::watch::Change>,
    ) {
        let reload = self.live.reload(&self.settings, changes);
        match &reload.error {
            Some(e) => {
                eprintln!(
                    "reload of {} failed (keeping the last good frame):\n{e}",
                    reload.what
                );
                self.error = Some(e.clone());
            }
            None => {
                eprintln!("reloaded {} in {:.1} ms", reload.what, reload.ms);
                self.error = None;
                self.frame_failed = false;
                self.refresh_watch();
                if changes.iter().any(|c| *c != crate::watch::Change::Shader) {
                    self.report_plan("reload");
                }
            }
        }
        self.last_reload = Some(reload);
    }

    /// Applies an overlay request.
    fn request(&mut self, request: Request) {
        let mut settings = self.settings.clone();
        match request {
            Request::Variant(v) => settings.variant = v,
            Request::Profile(p) => settings.profile = p,
            Request::Scene(s) => settings.scene = s,
            Request::Param(name, value) => {
                settings.overrides = settings.overrides.with(&name, value)
            }
            Request::DebugView(view) => {
                self.debug_view = view;
                return;
            }
        }
        self.change(settings, "overlay change");
    }

    /// Resizes the surface and compiles the plan at the new size.
    pub(crate) fn resize(&mut self, size: [u32; 2]) {
        if size[0] == 0 || size[1] == 0 || size == self.window_size {
            return;
        }
        self.window_size = size;
        let max = self.display.gpu.device.limits().max_texture_dimension_2d;
        if size[0] > max || size[1] > max {
            let e = format!(
                "a {}x{} window is larger than the device's textures ({max} per side)",
                size[0], size[1]
            );
            eprintln!("resize failed (keeping the last good frame):\n{e}");
            self.error = Some(e);
            return;
        }
        self.display.resize(size);
        let mut settings = self.settings.clone();
        settings.screen = size;
        self.change(settings, "resize");
    }

    /// One frame: input, render, blit, overlay, present; errors end the run.
    pub(crate) fn tick(&mut self) -> Result<(), String> {
        let now = Instant::now();
        let dt = now.duration_since(self.last_tick).as_secs_f64().min(0.25);
        self.last_tick = now;
        if std::mem::take(&mut self.input.toggle_overlay) {
            self.overlay_visible = !self.overlay_visible;
        }
        if self
            .input
            .apply(dt, &mut self.live.camera, &mut self.live.light)
        {
            if let Err(e) = self.live.apply_view() {
                self.error = Some(e);
            }
        }
        self.render()
    }

    fn render(&mut self) -> Result<(), String> {
        let texture = match self.display.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t)
            | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                self.display.reconfigure();
                return Ok(());
            }
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => {
                return Ok(())
            }
            other => return Err(format!("the window's surface failed: {other:?}")),
        };
        let target = texture
            .texture
            .create_view(&wgpu::TextureViewDescriptor::default());
        let device = self.display.gpu.device.clone();
        let queue = self.display.gpu.queue.clone();
        let validation = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("view frame"),
        });
        let ran = !self.frame_failed;
        if ran {
            if let Err(e) = self.frame_into(&mut encoder) {
                self.fail_frame(e);
            }
        }
        let image = self.shown_image()?;
        self.blit.draw(&device, &mut encoder, &image, &target);
        if self.overlay_visible {
            self.overlay_pass(&mut encoder, &target);
        }
        let index = queue.submit([encoder.finish()]);
        if let Some(e) = pollster::block_on(validation.pop()) {
            // Without the frame graph only the viewer's own passes ran: its own bug.
            if !ran {
                return Err(format!("the viewer's passes failed on the GPU: {e}"));
            }
            self.fail_frame(format!("the frame failed on the GPU: {e}"));
        }
        self.submissions.push_back(index);
        self.throttle()?;
        self.window.pre_present_notify();
        queue.present(texture);
        let plan = self.live.driver.plan().clone();
        for (_, stats) in self.live.driver.poll_stats().map_err(|e| e.to_string())? {
            self.history.add_stats(&plan, &stats);
        }
        self.history.presented();
        self.frame += 1;
        Ok(())
    }

    /// Stops running the frame graph after a failure, saying why; the window keeps showing
    /// the last good image.
    fn fail_frame(&mut self, error: String) {
        eprintln!(
            "the frame failed (showing the last good image until a reload or change \
             succeeds):\n{error}"
        );
        self.error = Some(error);
        self.frame_failed = true;
    }

    /// Records the frame graph into `encoder` (pipelined), or runs it to completion first
    /// (blocking; debug views read it back and need it finished).
    fn frame_into(&mut self, encoder: &mut wgpu::CommandEncoder) -> Result<(), String> {
        let driver = &mut self.live.driver;
        if let Some(view) = self.debug_view {
            let stats = driver.run_frame().map_err(|e| e.to_string())?;
            self.history.add_stats(driver.plan(), &stats);
            match view.draw(driver) {
                Ok(image) => {
                    let gpu = &self.display.gpu;
                    self.debug_texture = Some(upload(&gpu.device, &gpu.queue, &image));
                }
                Err(e) => {
                    self.error = Some(format!("debug view {}: {e}", view.name()));
                    self.debug_view = None;
                    self.debug_texture = None;
                }
            }
            return Ok(());
        }
        if self.blocking {
            let stats = driver.run_frame().map_err(|e| e.to_string())?;
            self.history.add_stats(driver.plan(), &stats);
            return Ok(());
        }
        driver.prepare_frame().map_err(|e| e.to_string())?;
        driver.encode_frame(encoder).map_err(|e| e.to_string())?;
        Ok(())
    }

    /// The debug view's image when one is shown, else the frame's final image.
    fn shown_image(&self) -> Result<wgpu::Texture, String> {
        match (&self.debug_view, &self.debug_texture) {
            (Some(_), Some(t)) => Ok(t.clone()),
            _ => self
                .live
                .driver
                .final_texture()
                .cloned()
                .map_err(|e| e.to_string()),
        }
    }

    /// Waits for the oldest submissions until at most [`FRAMES_IN_FLIGHT`] run.
    fn throttle(&mut self) -> Result<(), String> {
        while self.submissions.len() > FRAMES_IN_FLIGHT {
            let Some(oldest) = self.submissions.pop_front() else {
                break;
            };
            self.display
                .gpu
                .device
                .poll(wgpu::PollType::Wait {
                    submission_index: Some(oldest),
                    timeout: None,
                })
                .map_err(|e| format!("waiting for an earlier frame: {e}"))?;
        }
        Ok(())
    }

    /// Runs the overlay's UI, applies what it asks for and draws it.
    fn overlay_pass(&mut self, encoder: &mut wgpu::CommandEncoder, target: &wgpu::TextureView) {
        let size = [self.display.config.width, self.display.config.height];
        let device = self.display.gpu.device.clone();
        let queue = self.display.gpu.queue.clone();
        let mut requests = Vec::new();
        {
            let status = Status {
                history: &self.history,
                reload: self.last_reload.as_ref(),
                error: self.error.as_deref(),
                debug_view: self.debug_view,
                blocking: self.blocking,
            };
            let (settings, live, edits) = (&self.settings, &self.live, &mut self.edits);
            self.egui.run(&self.window, &device, &queue, size, |ctx| {
                requests = overlay(ctx, settings, live, &status, edits);
            });
        }
        self.egui.paint(&device, &queue, encoder, target);
        for request in requests {
            self.request(request);
        }
    }

    /// The frame and the overlay composed again into a texture of the window's size and
    /// read back as RGBA (what the window shows).
    pub(crate) fn composed_rgba(&mut self, overlay: bool) -> Result<(u32, u32, Vec<u8>), String> {
        let (w, h) = (self.display.config.width, self.display.config.height);
        let device = self.display.gpu.device.clone();
        let queue = self.display.gpu.queue.clone();
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("screenshot"),
            size: wgpu::Extent3d {
                width: w,
                height: h,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: self.display.config.format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("screenshot"),
        });
        let image = self.shown_image()?;
        self.blit.draw(&device, &mut encoder, &image, &view);
        if overlay {
            self.egui.paint(&device, &queue, &mut encoder, &view);
        }
        queue.submit([encoder.finish()]);
        let rgba = crate::texture_readback::read_rgba8(&device, &queue, &texture)?;
        Ok((w, h, rgba))
    }
}

/// The features the plan needs, and those every other variant's plan that compiles would
/// like (so a variant switch finds them on the device where the adapter has them); the
/// plan's own errors are positioned.
fn needed_features(settings: &Settings) -> Result<(wgpu::Features, wgpu::Features), String> {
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
fn watched(settings: &Settings, live: &LiveFrame) -> WatchedFiles {
    WatchedFiles::new(
        &settings.graph,
        live.desc.as_ref(),
        &settings.shaders,
        &settings.scene,
        &settings.profiles,
    )
}
