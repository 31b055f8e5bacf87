//! Host imports are checked against the graph's declarations and bound by name.
//!
//! What each test checks:
//! - `imports_are_checked_and_bound_by_name`: unbound, wrong-size and non-import errors; bound
//!   imports give exact sums

mod common;

use common::{executor, gpu, plan, ramp};

fn texture(format: wgpu::TextureFormat, width: u32) -> wgpu::Texture {
    gpu().device.create_texture(&wgpu::TextureDescriptor {
        label: Some("host"),
        size: wgpu::Extent3d {
            width,
            height: 8,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    })
}

#[test]
fn imports_are_checked_and_bound_by_name() {
    let plan = plan("imports.ron", &[]);
    let mut ex = executor(&plan);
    // Imports are the host's memory, not the plan's.
    assert_eq!(ex.allocated_bytes(), 16 * 8 * 4);
    assert_eq!(ex.allocated_bytes(), plan.memory.allocated_bytes);
    let err = ex.run_frame().unwrap_err().to_string();
    assert!(
        err.starts_with("import `host_") && err.contains("has not been bound"),
        "{err}"
    );

    let err = ex
        .import_texture("host_in", texture(wgpu::TextureFormat::R32Float, 8))
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "import `host_in` does not match its declaration: expected R32Float D2 16x8x1 with 1 mip(s), \
         got R32Float D2 8x8x1 with 1 mip(s)"
    );
    let err = ex
        .import_texture("out", texture(wgpu::TextureFormat::R32Float, 16))
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "`out` is not an import of the graph (imports: host_in, host_buf)"
    );

    let host_in = texture(wgpu::TextureFormat::R32Float, 16);
    let texels: Vec<f32> = (0..8)
        .flat_map(|y| (0..16).map(move |x| ramp(x, y)))
        .collect();
    gpu().queue.write_texture(
        host_in.as_image_copy(),
        bytemuck::cast_slice(&texels),
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(16 * 4),
            rows_per_image: Some(8),
        },
        host_in.size(),
    );
    let host_buf = gpu().device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("host_buf"),
        size: 64,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let offsets: Vec<f32> = (0..16).map(|x| x as f32 * 0.5).collect();
    gpu()
        .queue
        .write_buffer(&host_buf, 0, bytemuck::cast_slice(&offsets));
    ex.import_texture("host_in", host_in).unwrap();
    ex.import_buffer("host_buf", host_buf).unwrap();
    ex.run_frame().unwrap();
    let out = ex.read_f32("out").unwrap();
    let wrong = (0..8)
        .flat_map(|y| (0..16).map(move |x| (x, y)))
        .filter(|&(x, y)| out.texel(x, y)[0] != ramp(x, y) + x as f32 * 0.5)
        .count();
    assert_eq!(wrong, 0);
    let err = ex.read_f32("host_in").unwrap_err().to_string();
    assert_eq!(
        err,
        "cannot read back `host_in`: the imported texture lacks COPY_SRC usage"
    );

    // The same plan keeps the imports; a resize drops the texture that no longer fits.
    ex.rebuild(&plan).unwrap();
    ex.run_frame().unwrap();
    ex.rebuild(&common::plan("imports.ron", &[("w", 24.0)]))
        .unwrap();
    let err = ex.run_frame().unwrap_err().to_string();
    assert_eq!(
        err,
        "import `host_in` has not been bound (call import_texture / import_buffer)"
    );
}
