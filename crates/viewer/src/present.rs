//! One frame of the viewer: input, the frame graph (pipelined or blocking), the blit, the
//! overlay, the submission and the present; and the composed image for screenshots.

use crate::debug_view::upload;
use crate::overlay::{overlay, Status};
use crate::viewer::Viewer;
use epigraph_resources::FRAMES_IN_FLIGHT;
use std::time::Instant;

/// Frames between updates of the window title's frame rate.
const TITLE_EVERY: usize = 30;

impl Viewer {
    /// One frame: input, render, blit, overlay, present; errors end the run.
    pub(crate) fn tick(&mut self) -> Result<(), String> {
        let now = Instant::now();
        let dt = now.duration_since(self.last_tick).as_secs_f64().min(0.25);
        self.last_tick = now;
        if std::mem::take(&mut self.input.toggle_overlay) {
            self.overlay_visible = !self.overlay_visible;
        }
        if std::mem::take(&mut self.input.take_screenshot) {
            // What the window shows, overlay included when it is up.
            let path = self.screenshot_path.clone();
            if let Err(e) = self.screenshot(&path, self.overlay_visible) {
                eprintln!("{e}");
                self.error = Some(e);
            }
        }
        let live = &mut self.live;
        let selected = &mut live.lights[live.selected];
        if self.input.apply(dt, &mut live.camera, selected) {
            if let Err(e) = self.move_view() {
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
        if self.frame.is_multiple_of(TITLE_EVERY) {
            let [w, h] = self.live.driver.screen();
            self.window.set_title(&format!(
                "epigraph view: {} {w}x{h}, {:.1} fps",
                self.settings.variant.name,
                self.history.fps()
            ));
        }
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
