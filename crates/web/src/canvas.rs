//! The page's canvas as a WebGPU surface the frame's back buffer is copied into: the canvas
//! is `rgba8unorm` and the back buffer `rgba8unorm-srgb`, formats that differ only in sRGB,
//! so a copy moves the PNG's bytes as they are, without a draw.

use web_sys::HtmlCanvasElement;

/// The canvas's format: copy-compatible with the back buffer, and one every browser offers.
pub const CANVAS_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// The canvas's surface and its configuration.
pub struct Canvas {
    /// The element.
    pub element: HtmlCanvasElement,
    /// Its WebGPU context.
    pub surface: wgpu::Surface<'static>,
    config: Option<wgpu::SurfaceConfiguration>,
}

impl Canvas {
    /// The surface of `element` on `instance`.
    pub fn new(instance: &wgpu::Instance, element: HtmlCanvasElement) -> Result<Canvas, String> {
        let surface = instance
            .create_surface(wgpu::SurfaceTarget::Canvas(element.clone()))
            .map_err(|e| format!("cannot use the canvas for WebGPU: {e}"))?;
        Ok(Canvas {
            element,
            surface,
            config: None,
        })
    }

    /// Sizes the canvas (its pixels, not its CSS size) to `screen` and configures the surface
    /// for it, when either changed.
    pub fn fit(&mut self, device: &wgpu::Device, screen: [u32; 2]) {
        let [width, height] = screen;
        if self
            .config
            .as_ref()
            .is_some_and(|c| c.width == width && c.height == height)
        {
            return;
        }
        self.element.set_width(width);
        self.element.set_height(height);
        let config = wgpu::SurfaceConfiguration {
            usage: wgpu::TextureUsages::COPY_DST | wgpu::TextureUsages::RENDER_ATTACHMENT,
            format: CANVAS_FORMAT,
            width,
            height,
            present_mode: wgpu::PresentMode::Fifo,
            desired_maximum_frame_latency: 2,
            alpha_mode: wgpu::CompositeAlphaMode::Opaque,
            view_formats: vec![],
            color_space: Default::default(),
        };
        self.surface.configure(device, &config);
        self.config = Some(config);
    }

    /// This frame's canvas texture; `None` when the browser has none to give now (the frame
    /// is then skipped, as a hidden tab's is).
    pub fn current(&self) -> Result<Option<wgpu::SurfaceTexture>, String> {
        match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t)
            | wgpu::CurrentSurfaceTexture::Suboptimal(t) => Ok(Some(t)),
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => {
                Ok(None)
            }
            other => Err(format!("the canvas gave no texture: {other:?}")),
        }
    }
}

/// Records a copy of `image` into `target`, which has its size.
pub fn copy_into(
    encoder: &mut wgpu::CommandEncoder,
    image: &wgpu::Texture,
    target: &wgpu::Texture,
) {
    encoder.copy_texture_to_texture(image.as_image_copy(), target.as_image_copy(), image.size());
}
