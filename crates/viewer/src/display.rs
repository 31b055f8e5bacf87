//! The window's surface and a device opened on an adapter that can present to it.

use epigraph_resources::gpu::{choose, ADAPTER_ENV};
use epigraph_resources::{Gpu, GpuRequest};
use std::sync::Arc;
use winit::window::Window;

/// The surface, its configuration and the device that draws into it.
pub struct Display {
    /// The window's surface.
    pub surface: wgpu::Surface<'static>,
    /// How it is configured (format, size, present mode).
    pub config: wgpu::SurfaceConfiguration,
    /// The device, shared with the frame.
    pub gpu: Gpu,
}

impl Display {
    /// Creates the surface of `window` and a device with `features`, and those of `wanted`
    /// the adapter has, on the preferred adapter that presents to it (`EPIGRAPH_ADAPTER`
    /// filters as for every other command); `no_vsync` asks for a present mode that does not
    /// wait for the display.
    pub fn new(
        window: Arc<Window>,
        features: wgpu::Features,
        wanted: wgpu::Features,
        no_vsync: bool,
    ) -> Result<Display, String> {
        quiet_device_select();
        let backends = wgpu::Backends::PRIMARY;
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
            backends,
            ..wgpu::InstanceDescriptor::new_with_display_handle(Box::new(window.clone()))
        });
        let size = window.inner_size();
        let surface = instance
            .create_surface(window)
            .map_err(|e| format!("cannot create the window's surface: {e}"))?;
        let adapters: Vec<wgpu::Adapter> =
            pollster::block_on(instance.enumerate_adapters(backends))
                .into_iter()
                .filter(|a| a.is_surface_supported(&surface))
                .collect();
        if adapters.is_empty() {
            return Err(
                "no adapter can present to the window; on Linux without a GPU install \
                        the software Vulkan driver: `apt-get install mesa-vulkan-drivers`"
                    .to_owned(),
            );
        }
        let filter = std::env::var(ADAPTER_ENV).ok();
        let filter = filter.as_deref().filter(|f| !f.trim().is_empty());
        let adapter = choose(adapters, filter).map_err(|e| e.to_string())?;
        let features = features | (wanted & adapter.features());
        let gpu = Gpu::with_adapter(
            adapter,
            &GpuRequest {
                features,
                ..Default::default()
            },
        )
        .map_err(|e| e.to_string())?;
        let config = configuration(&surface, &gpu.adapter, [size.width, size.height], no_vsync)?;
        surface.configure(&gpu.device, &config);
        Ok(Display {
            surface,
            config,
            gpu,
        })
    }

    /// Configures the surface for a new window size (zero sizes are skipped: minimised).
    pub fn resize(&mut self, size: [u32; 2]) {
        if size[0] == 0 || size[1] == 0 {
            return;
        }
        self.config.width = size[0];
        self.config.height = size[1];
        self.surface.configure(&self.gpu.device, &self.config);
    }

    /// Configures the surface again with its current settings (after it was outdated).
    pub fn reconfigure(&self) {
        self.surface.configure(&self.gpu.device, &self.config);
    }
}

/// Turns Mesa's device-select layer off unless the user set it, as the headless commands
/// do: it orders adapters, which [`choose`] does itself, and prints an error about
/// `XDG_RUNTIME_DIR` on machines without a desktop login.
fn quiet_device_select() {
    if std::env::var_os("NODEVICE_SELECT").is_none() {
        std::env::set_var("NODEVICE_SELECT", "1");
    }
}

/// The adapter's default configuration with an sRGB format where there is one (the frame's
/// back buffer is sRGB, so the blit copies values), copyable for screenshots where allowed.
fn configuration(
    surface: &wgpu::Surface<'_>,
    adapter: &wgpu::Adapter,
    size: [u32; 2],
    no_vsync: bool,
) -> Result<wgpu::SurfaceConfiguration, String> {
    let mut config = surface
        .get_default_config(adapter, size[0].max(1), size[1].max(1))
        .ok_or("the adapter cannot present to the window's surface")?;
    let caps = surface.get_capabilities(adapter);
    if let Some(&srgb) = caps.formats.iter().find(|f| f.is_srgb()) {
        config.format = srgb;
    }
    if no_vsync {
        let fast = [wgpu::PresentMode::Immediate, wgpu::PresentMode::Mailbox];
        if let Some(&mode) = fast.iter().find(|m| caps.present_modes.contains(m)) {
            config.present_mode = mode;
        }
    }
    Ok(config)
}
