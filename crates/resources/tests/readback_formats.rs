//! Readback of every supported format, a render pass with depth test and write, and PNG/EXR
//! files written from real readbacks.
//!
//! What each test checks:
//! - `every_format_reads_back_its_values`: exact values in 6 storage formats, sRGB within 0.004,
//!   depth 0.25 / 1.0, depth test
//! - `png_and_exr_are_written_from_readbacks`: PNG bytes (124, 124, 255) for linear 0.2; EXR values
//!   exact
//! - `a_readback_that_does_not_wait_gets_the_same_bytes_once_the_device_is_polled`: the web's
//!   readback (`read_texture_later`) against the waiting one, and one texel's bytes

mod common;

use common::{executor, plan, ramp};
use epigraph_resources::{save_exr, save_png, ToneMap};

fn check(
    ex: &epigraph_resources::Executor,
    name: &str,
    expected: impl Fn(u32, u32) -> Vec<f32>,
    tolerance: f32,
) {
    let r = ex.read_f32(name).unwrap();
    assert_eq!((r.width, r.height, r.layers), (16, 8, 1), "{name}");
    for y in 0..8 {
        for x in 0..16 {
            let want = expected(x, y);
            let got = r.texel(x, y);
            let close = got.len() == want.len()
                && got
                    .iter()
                    .zip(&want)
                    .all(|(g, w)| (g - w).abs() <= tolerance);
            assert!(
                close,
                "{name} at ({x}, {y}): got {got:?}, expected {want:?}"
            );
        }
    }
}

#[test]
fn every_format_reads_back_its_values() {
    let plan = plan("formats.ron", &[]);
    let mut ex = executor(&plan);
    ex.run_frame().unwrap();
    let (xf, yf) = (|x: u32| x as f32, |y: u32| y as f32);
    check(&ex, "f_r32", |x, y| vec![ramp(x, y)], 0.0);
    check(&ex, "f_rg32", |x, y| vec![xf(x), yf(y)], 0.0);
    check(&ex, "f_rgba32", |x, y| vec![xf(x), yf(y), 1.5, -2.0], 0.0);
    check(
        &ex,
        "f_rgba16",
        |x, y| vec![xf(x) * 0.5, yf(y) * 0.25, 1024.0, -3.0],
        0.0,
    );
    check(&ex, "f_r32u", |x, y| vec![(x * 7 + y * 1000) as f32], 0.0);
    check(
        &ex,
        "f_rgba8",
        |x, y| vec![(x * 17) as f32 / 255.0, (y * 17) as f32 / 255.0, 1.0, 0.0],
        0.0,
    );
    // sRGB storage quantises in the encoded domain: within half a step of 8 bits.
    let left = |x: u32| x < 8;
    check(
        &ex,
        "f_srgb",
        |x, _| {
            if left(x) {
                vec![0.5, 0.25, 1.0, 1.0]
            } else {
                vec![0.0, 0.0, 0.0, 1.0]
            }
        },
        0.004,
    );
    check(
        &ex,
        "depth",
        |x, _| vec![if left(x) { 0.25 } else { 1.0 }],
        0.0,
    );
    check(
        &ex,
        "tested",
        |x, _| if left(x) { vec![0.0; 4] } else { vec![1.0; 4] },
        0.0,
    );
}

#[test]
fn png_and_exr_are_written_from_readbacks() {
    let plan = plan("formats.ron", &[]);
    let mut ex = executor(&plan);
    ex.run_frame().unwrap();
    let dir = std::env::temp_dir().join(format!("epigraph-formats-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let png = dir.join("rgba8.png");
    save_png(
        &ex.read_f32("f_rgba8").unwrap(),
        &png,
        ToneMap::Clamp { exposure: 1.0 },
    )
    .unwrap();
    let image = image::open(&png).unwrap().into_rgb8();
    assert_eq!(image.dimensions(), (16, 8));
    // Texel (3, 3) holds exactly 51/255 = 0.2 in red and green, 1 in blue; sRGB(0.2) * 255
    // = 123.56.
    assert_eq!(image.get_pixel(3, 3).0, [124, 124, 255]);
    assert_eq!(image.get_pixel(15, 0).0, [255, 0, 255]);
    let exr = dir.join("rgba32.exr");
    save_exr(&ex.read_f32("f_rgba32").unwrap(), &exr).unwrap();
    let back = image::open(&exr).unwrap().into_rgba32f();
    assert_eq!(back.get_pixel(13, 5).0, [13.0, 5.0, 1.5, -2.0]);
}

#[test]
fn a_readback_that_does_not_wait_gets_the_same_bytes_once_the_device_is_polled() {
    let plan = plan("formats.ron", &[]);
    let mut ex = executor(&plan);
    ex.run_frame().unwrap();
    let gpu = common::gpu();
    let texture = ex.texture("f_rgba8").unwrap();
    let waited =
        epigraph_resources::readback::read_texture(&gpu.device, &gpu.queue, texture, 4).unwrap();
    let (send, receive) = std::sync::mpsc::channel();
    epigraph_resources::readback::read_texture_later(
        &gpu.device,
        &gpu.queue,
        texture,
        4,
        move |r| {
            send.send(r).unwrap();
        },
    );
    // Nothing arrives before the device is polled: the call itself never waits.
    assert!(receive.try_recv().is_err());
    gpu.device
        .poll(wgpu::PollType::wait_indefinitely())
        .unwrap();
    let later = receive.recv().unwrap().unwrap();
    assert_eq!(later.len(), 16 * 8 * 4);
    assert_eq!(later, waited);
    // Texel (3, 2) of the ramp: x * 17, y * 17, 255, 0.
    assert_eq!(&later[(2 * 16 + 3) * 4..][..4], &[51, 34, 255, 0]);
}
