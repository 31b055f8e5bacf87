//! The frame crate's debug views shown in the window instead of the frame: each frame is
//! read back, the view drawn on the CPU and uploaded for the blit.

use epigraph_frame::debug_views::debug_views;
use epigraph_frame::FrameDriver;
use epigraph_resources::Readback;

/// Draw every how-many-th slice's line in the end-points view (as `debug-views` does).
const LINE_EVERY: usize = 8;

/// A debug view by the name scripts and the overlay use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DebugView {
    /// Sample classification over the screen.
    Samples,
    /// Sample classification in epipolar space (x = sample, y = slice).
    SamplesEpipolar,
    /// Slice entry and exit points.
    EndPoints,
    /// The pixels the fix-up pass marched.
    FixupMask,
}

/// Every view, in overlay order.
pub const DEBUG_VIEWS: [DebugView; 4] = [
    DebugView::Samples,
    DebugView::SamplesEpipolar,
    DebugView::EndPoints,
    DebugView::FixupMask,
];

impl DebugView {
    /// Its name.
    pub fn name(self) -> &'static str {
        match self {
            DebugView::Samples => "samples",
            DebugView::SamplesEpipolar => "samples_epipolar",
            DebugView::EndPoints => "end_points",
            DebugView::FixupMask => "fixup_mask",
        }
    }

    /// The view called `name`; the error lists the names.
    pub fn by_name(name: &str) -> Result<DebugView, String> {
        DEBUG_VIEWS
            .into_iter()
            .find(|v| v.name() == name)
            .ok_or_else(|| {
                let names: Vec<&str> = DEBUG_VIEWS.iter().map(|v| v.name()).collect();
                format!(
                    "unknown debug view `{name}`; expected one of: {}",
                    names.join(", ")
                )
            })
    }

    /// Draws the view of the driver's last frame (waits for it); epipolar variants only.
    pub fn draw(self, driver: &FrameDriver) -> Result<Readback, String> {
        let views = debug_views(driver, LINE_EVERY).map_err(|e| e.to_string())?;
        Ok(match self {
            DebugView::Samples => views.samples_screen,
            DebugView::SamplesEpipolar => views.samples_epipolar,
            DebugView::EndPoints => views.end_points,
            DebugView::FixupMask => views.fixup_mask,
        })
    }
}

/// An RGBA float texture holding `image`, for the blit.
pub fn upload(device: &wgpu::Device, queue: &wgpu::Queue, image: &Readback) -> wgpu::Texture {
    let size = wgpu::Extent3d {
        width: image.width,
        height: image.height,
        depth_or_array_layers: 1,
    };
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("debug view"),
        size,
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba32Float,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    let texels = (image.width * image.height) as usize;
    let c = image.channels as usize;
    let rgba: Vec<f32> = (0..texels)
        .flat_map(|i| {
            let t = &image.data[i * c..i * c + c];
            [
                t[0],
                *t.get(1).unwrap_or(&t[0]),
                *t.get(2).unwrap_or(&t[0]),
                1.0,
            ]
        })
        .collect();
    queue.write_texture(
        texture.as_image_copy(),
        bytemuck::cast_slice(&rgba),
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(image.width * 16),
            rows_per_image: Some(image.height),
        },
        size,
    );
    texture
}
