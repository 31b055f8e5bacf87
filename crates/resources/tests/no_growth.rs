//! Hundreds of frames hold memory steady, blocking (`run_frame`) and pipelined
//! (`submit_frame` + `poll_stats`): after warm-up, the same wgpu objects of every kind stay
//! alive and resident memory stays within a small margin, with timestamps on, a cached pass,
//! imports alternating every frame, uniforms changing every tenth and a compute and a fragment
//! pass a uniform steers.

mod common;

use common::frame_loop::{host_buffer, host_input, loop_executor, target, HostBuffer, HostInput};
use common::{gpu, Shade};
use epigraph_resources::{Executor, FRAMES_IN_FLIGHT};

/// Frames after warm-up, and the resident growth allowed over them (7 KiB a frame): lavapipe
/// compiling the steered pass again at every bind grew 159 KiB a frame here.
const FRAMES: u64 = 300;
const RSS_MARGIN_KIB: i64 = 2048;

/// What wgpu-hal counts on Vulkan (its texture count is not kept there; texture bytes are).
#[derive(Debug, PartialEq)]
struct Live {
    buffers: isize,
    texture_views: isize,
    bind_groups: isize,
    query_sets: isize,
    command_encoders: isize,
    samplers: isize,
    buffer_bytes: isize,
    texture_bytes: isize,
}

fn live() -> Live {
    let hal = gpu().device.get_internal_counters().hal;
    Live {
        buffers: hal.buffers.read(),
        texture_views: hal.texture_views.read(),
        bind_groups: hal.bind_groups.read(),
        query_sets: hal.query_sets.read(),
        command_encoders: hal.command_encoders.read(),
        samplers: hal.samplers.read(),
        buffer_bytes: hal.buffer_memory.read(),
        texture_bytes: hal.texture_memory.read(),
    }
}

fn rss_kib() -> i64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap_or_else(|| panic!("no VmRSS in /proc/self/status"))
}

struct Host {
    inputs: [HostInput; 2],
    buffers: [HostBuffer; 2],
    targets: [wgpu::Texture; 2],
}

#[derive(Debug, Clone, Copy)]
enum Mode {
    Blocking,
    Pipelined,
}

/// Runs frames `range`: imports alternate every frame (the buffer every third), the shade
/// block changes every tenth (the cached table runs again).
fn run(ex: &mut Executor, host: &Host, mode: Mode, range: std::ops::Range<u64>) {
    for frame in range {
        let (i, b) = ((frame % 2) as usize, (frame / 3 % 2) as usize);
        ex.import_texture("host_in", host.inputs[i].texture.clone())
            .unwrap();
        ex.import_buffer("host_buf", host.buffers[b].buffer.clone())
            .unwrap();
        ex.import_texture("target", host.targets[i].clone())
            .unwrap();
        if frame % 10 == 0 {
            let shade = Shade::new(2.0 + (frame / 10 % 2) as f32, 1.0);
            ex.set_uniform("shade", &shade).unwrap();
        }
        match mode {
            Mode::Blocking => assert!(ex.run_frame().unwrap().timestamps),
            Mode::Pipelined => {
                ex.submit_frame().unwrap();
                ex.poll_stats().unwrap();
            }
        }
    }
    ex.finish_frames().unwrap();
}

#[test]
fn hundreds_of_frames_keep_objects_and_memory_flat() {
    let host = Host {
        inputs: [host_input(|x, _| x as f32), host_input(|_, y| y as f32)],
        buffers: [host_buffer(|x| x as f32), host_buffer(|_| 1.0)],
        targets: [target(), target()],
    };
    for mode in [Mode::Blocking, Mode::Pipelined] {
        let mut ex = loop_executor();
        run(&mut ex, &host, mode, 0..60);
        let (objects, rss, groups) = (live(), rss_kib(), ex.bind_groups_created());
        run(&mut ex, &host, mode, 60..60 + FRAMES);
        let after = live();
        // wgpu keeps finished command encoders in a pool for reuse, as large as the most
        // submissions that were ever unfinished at once: the machine's load decides that, up
        // to the executor's frames in flight (each with its timestamp resolve), not the count
        // of frames.
        let pool_bound = objects.command_encoders + 2 * FRAMES_IN_FLIGHT as isize;
        assert!(
            after.command_encoders <= pool_bound,
            "{mode:?}: {} command encoders after, {} after warm-up",
            after.command_encoders,
            objects.command_encoders
        );
        assert_eq!(
            Live {
                command_encoders: objects.command_encoders,
                ..after
            },
            objects,
            "{mode:?}: wgpu objects alive after warm-up and after"
        );
        assert_eq!(ex.bind_groups_created(), groups, "{mode:?}");
        let grown = rss_kib() - rss;
        assert!(
            grown <= RSS_MARGIN_KIB,
            "{mode:?}: resident memory grew {grown} KiB over {FRAMES} frames"
        );
    }
}
