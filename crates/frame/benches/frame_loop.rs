//! CPU cost of one frame of the host graph `graphs/frame.ron` on the host's side:
//! `prepare_frame` + `encode_frame` into an encoder (uniform upload, cached-pass decision,
//! bindings, recording, timestamp resolve) for the default scene with the `lavapipe` and
//! `high_quality` profiles at 640x360. Nothing is submitted: the GPU's time is not in it.
//!
//! `cargo bench -p epigraph-frame --bench frame_loop`

mod common;

use criterion::{criterion_group, criterion_main, Criterion};

fn prepare_encode(c: &mut Criterion) {
    for profile in ["lavapipe", "high_quality"] {
        let spec = common::spec("epipolar", profile, [640, 360]);
        let (gpu, mut driver) = common::driver(&spec);
        let passes = driver.plan().passes.len();
        let label = format!("prepare+encode frame.ron {profile} 640x360 ({passes} passes)");
        c.bench_function(&label, |b| {
            b.iter(|| {
                let mut encoder = gpu.device.create_command_encoder(&Default::default());
                driver.prepare_frame().expect("prepare");
                driver.encode_frame(&mut encoder).expect("encode");
                encoder.finish()
            })
        });
    }
}

criterion_group!(benches, prepare_encode);
criterion_main!(benches);
