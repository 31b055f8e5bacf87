//! egui on the viewer's device: window input in, paint jobs out, drawn over the frame.

use std::sync::Arc;
use winit::event::WindowEvent;
use winit::window::Window;

/// The egui context, its winit glue and its wgpu renderer, with the last frame's output (a
/// screenshot draws it again).
pub struct EguiLayer {
    state: egui_winit::State,
    renderer: egui_wgpu::Renderer,
    jobs: Vec<egui::ClippedPrimitive>,
    screen: egui_wgpu::ScreenDescriptor,
    to_free: Vec<egui::TextureId>,
}

impl EguiLayer {
    /// A layer drawing into targets of `format`.
    pub fn new(window: &Arc<Window>, device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let ctx = egui::Context::default();
        if let Err(e) = crate::fonts::install_font(&ctx) {
            eprintln!("{e}");
        }
        let max_side = device.limits().max_texture_dimension_2d as usize;
        let state = egui_winit::State::new(
            ctx,
            egui::ViewportId::ROOT,
            window.as_ref(),
            Some(window.scale_factor() as f32),
            None,
            Some(max_side),
        );
        let renderer =
            egui_wgpu::Renderer::new(device, format, egui_wgpu::RendererOptions::default());
        EguiLayer {
            state,
            renderer,
            jobs: Vec::new(),
            screen: egui_wgpu::ScreenDescriptor {
                size_in_pixels: [1, 1],
                pixels_per_point: 1.0,
            },
            to_free: Vec::new(),
        }
    }

    /// Gives egui a window event; whether it used it (the camera then ignores it).
    pub fn event(&mut self, window: &Window, event: &WindowEvent) -> bool {
        self.state.on_window_event(window, event).consumed
    }

    /// Runs `ui` for this frame (egui may call it more than once) and uploads what it drew;
    /// [`Self::paint`] draws it.
    pub fn run(
        &mut self,
        window: &Window,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        size: [u32; 2],
        mut ui: impl FnMut(&egui::Context),
    ) {
        let input = self.state.take_egui_input(window);
        let ctx = self.state.egui_ctx().clone();
        let output = ctx.run_ui(input, |root| ui(root.ctx()));
        self.state
            .handle_platform_output(window, output.platform_output);
        self.jobs = ctx.tessellate(output.shapes, output.pixels_per_point);
        self.screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: size,
            pixels_per_point: output.pixels_per_point,
        };
        // Textures freed last frame were drawn with for the last time then.
        for id in std::mem::take(&mut self.to_free) {
            self.renderer.free_texture(&id);
        }
        let mut delta = output.textures_delta;
        for (id, deltas) in delta.set.drain() {
            for image in deltas {
                self.renderer.update_texture(device, queue, id, &image);
            }
        }
        self.to_free.extend(delta.free.drain());
    }

    /// Draws the last frame's overlay over `target` (its pixels are kept).
    pub fn paint(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
    ) {
        let extra = self
            .renderer
            .update_buffers(device, queue, encoder, &self.jobs, &self.screen);
        if !extra.is_empty() {
            queue.submit(extra);
        }
        let pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("overlay"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: target,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Load,
                    store: wgpu::StoreOp::Store,
                },
            })],
            ..Default::default()
        });
        self.renderer
            .render(&mut pass.forget_lifetime(), &self.jobs, &self.screen);
    }
}
