//! The embeddable frame loop: a host records its own work before and after the frame into
//! one encoder and submits once; stats arrive frames later tagged with their frame, in
//! order, each once, from a ring of timestamp slots that never grows.

mod common;

use common::frame_loop::{
    expected, expected_mixed, host_buffer, host_input, loop_executor, read_target, target,
    HostBuffer,
};
use common::gpu;
use epigraph_resources::{Executor, FrameId, TIMING_RING};

/// The loop graph on an executor with its uniforms set and `target` imported.
fn with_target(target: &wgpu::Texture) -> (Executor, HostBuffer) {
    let mut ex = loop_executor();
    let buffer = host_buffer(|x| x as f32);
    ex.import_buffer("host_buf", buffer.buffer.clone()).unwrap();
    ex.import_texture("target", target.clone()).unwrap();
    (ex, buffer)
}

#[test]
fn a_host_encoder_holds_its_own_passes_around_the_frame() {
    let target = target();
    let (mut ex, buffer) = with_target(&target);
    // The host fills the graph's input from its own staging texture in the same encoder,
    // and copies the graph's target out after it.
    let staging = host_input(|x, y| 500.0 + x as f32 * y as f32);
    let input = common::frame_loop::texture(
        "host_in",
        wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
    );
    let copy_of_target = common::frame_loop::texture(
        "copy",
        wgpu::TextureUsages::COPY_DST | wgpu::TextureUsages::COPY_SRC,
    );
    ex.import_texture("host_in", input.clone()).unwrap();
    let frame = ex.prepare_frame().unwrap();
    let mut encoder = gpu().device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_texture(
        staging.texture.as_image_copy(),
        input.as_image_copy(),
        input.size(),
    );
    assert_eq!(ex.encode_frame(&mut encoder).unwrap(), frame);
    encoder.copy_texture_to_texture(
        target.as_image_copy(),
        copy_of_target.as_image_copy(),
        target.size(),
    );
    gpu().queue.submit([encoder.finish()]);
    let stats = ex.finish_frames().unwrap();
    assert_eq!(read_target(&copy_of_target), expected(&staging, &buffer));
    // The pass a uniform steers reads the block's values however it is bound.
    let off =
        |(got, want): (&f32, f64)| (f64::from(*got) - want).abs() > 1e-4 * want.abs().max(1.0);
    for name in ["mixed", "mixed_drawn"] {
        let mixed = ex.read_f32(name).unwrap().data;
        let wrong = mixed
            .iter()
            .zip(expected_mixed())
            .filter(|&p| off(p))
            .count();
        assert_eq!(wrong, 0, "{name}: {mixed:?}");
    }
    assert_eq!(stats.len(), 1);
    assert_eq!(stats[0].0, frame);
    let names: Vec<&str> = stats[0].1.passes.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "build_table",
            "fill",
            "combine",
            "present",
            "mix",
            "mix_drawn"
        ]
    );
    assert!(stats[0].1.timestamps);
    let spans: Vec<_> = stats[0].1.passes.iter().map(|p| p.gpu.unwrap()).collect();
    assert!(spans.iter().all(|s| s.end_ns > s.begin_ns), "{spans:?}");
    // The frame's wall time is its GPU span: from the first begin to the last end.
    let last_end = spans.iter().map(|s| s.end_ns).fold(0.0, f64::max);
    assert_eq!(stats[0].1.wall_ms, last_end * 1e-6);
}

#[test]
fn pipelined_frames_deliver_each_frames_stats_once_in_order() {
    let target = target();
    let (mut ex, buffer) = with_target(&target);
    let input = host_input(|x, y| (x + y) as f32);
    ex.import_texture("host_in", input.texture.clone()).unwrap();
    let mut submitted = Vec::new();
    let mut polled = Vec::new();
    for _ in 0..12 {
        submitted.push(ex.submit_frame().unwrap());
        polled.extend(ex.poll_stats().unwrap());
    }
    polled.extend(ex.finish_frames().unwrap());
    let ids: Vec<FrameId> = polled.iter().map(|(id, _)| *id).collect();
    assert_eq!(ids, submitted);
    assert_eq!(submitted, (1..=12).map(FrameId).collect::<Vec<_>>());
    // Two frames in flight and three slots: every frame is timed.
    assert!(polled.iter().all(|(_, s)| s.timestamps), "{polled:?}");
    // The table ran in frame 1 only.
    let table_ran: Vec<bool> = polled
        .iter()
        .map(|(_, s)| s.passes[0].gpu.is_some())
        .collect();
    assert_eq!(table_ran, [[true].as_slice(), &[false; 11]].concat());
    assert_eq!(read_target(&target), expected(&input, &buffer));
    // The blocking frame after them is timed and numbered on.
    let stats = ex.run_frame().unwrap();
    assert!(stats.timestamps && stats.passes[1].gpu.is_some());
    assert!(
        ex.poll_stats().unwrap().is_empty(),
        "run_frame took its own stats"
    );
}

#[test]
fn a_full_ring_leaves_the_next_frame_untimed_and_a_dropped_encoder_frees_its_slot() {
    let target = target();
    let (mut ex, _buffer) = with_target(&target);
    ex.import_texture("host_in", host_input(|_, _| 1.0).texture)
        .unwrap();
    // Encoded, not yet submitted: every slot stays taken.
    let mut held = Vec::new();
    for _ in 0..TIMING_RING + 1 {
        let mut encoder = gpu().device.create_command_encoder(&Default::default());
        ex.encode_frame(&mut encoder).unwrap();
        held.push(encoder);
    }
    let dropped = held.pop().map(|e| e.finish());
    drop(dropped);
    // The untimed frame's stats are ready at once; the timed ones wait for the GPU.
    let early = ex.poll_stats().unwrap();
    assert_eq!(early.len(), 1);
    assert_eq!(early[0].0, FrameId(TIMING_RING as u64 + 1));
    assert!(!early[0].1.timestamps);
    // The first is submitted, the second dropped: its slot comes back without times.
    let mut held = held.into_iter();
    let first = held.next().unwrap();
    gpu().queue.submit([first.finish()]);
    drop(held.next());
    let rest: Vec<_> = held.map(|e| e.finish()).collect();
    gpu().queue.submit(rest);
    let late = ex.finish_frames().unwrap();
    let summary: Vec<(u64, bool)> = late.iter().map(|(id, s)| (id.0, s.timestamps)).collect();
    assert_eq!(summary, [(1, true), (2, false), (3, true)]);
    // Every slot is free again: the next frame is timed.
    assert!(ex.run_frame().unwrap().timestamps);
}
