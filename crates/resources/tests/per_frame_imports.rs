//! A host importing a different texture, target and buffer every frame: only the passes using
//! an import are rebound, bindings are kept per set of imports (so alternating costs nothing
//! after warm-up), and every frame renders from the resources imported for it.

mod common;

use common::frame_loop::{expected, host_buffer, host_input, loop_executor, read_target, target};

#[test]
fn alternating_imports_rebind_only_their_passes_and_stop_creating_bind_groups() {
    let mut ex = loop_executor();
    let inputs = [
        host_input(|x, y| 1000.0 + x as f32 + 16.0 * y as f32),
        host_input(|x, _| 3000.0 + 2.0 * x as f32),
    ];
    let buffers = [
        host_buffer(|x| 0.5 * x as f32),
        host_buffer(|x| 0.25 * x as f32),
    ];
    let targets = [target(), target()];
    let mut created = Vec::new();
    for frame in 0..100 {
        // Input and target alternate every frame, the buffer every fourth.
        let (i, b) = (frame % 2, frame / 4 % 2);
        ex.import_texture("host_in", inputs[i].texture.clone())
            .unwrap();
        ex.import_buffer("host_buf", buffers[b].buffer.clone())
            .unwrap();
        ex.import_texture("target", targets[i].clone()).unwrap();
        ex.run_frame().unwrap();
        let want = expected(&inputs[i], &buffers[b]);
        assert_eq!(ex.read_f32("target").unwrap().data, want, "frame {frame}");
        // The other target still holds the frame before's image.
        if frame > 0 {
            let (pi, pb) = ((frame - 1) % 2, (frame - 1) / 4 % 2);
            let before = expected(&inputs[pi], &buffers[pb]);
            assert_eq!(read_target(&targets[1 - i]), before, "frame {frame}");
        }
        created.push(ex.bind_groups_created());
    }
    // One group per pass: build_table, fill, mix and mix_drawn once, present once per target
    // (2), combine once per (input, buffer) pair (4), all seen by frame 5.
    assert_eq!(&created[..6], [6, 8, 8, 8, 9, 10]);
    assert!(created[6..].iter().all(|&c| c == 10), "{created:?}");
    assert!(ex.skipped(0), "the table was built once");
}

#[test]
fn importing_the_same_resources_again_creates_nothing() {
    let mut ex = loop_executor();
    let input = host_input(|x, _| x as f32);
    let buffer = host_buffer(|_| 0.0);
    let target = target();
    for _ in 0..3 {
        ex.import_texture("host_in", input.texture.clone()).unwrap();
        ex.import_buffer("host_buf", buffer.buffer.clone()).unwrap();
        ex.import_texture("target", target.clone()).unwrap();
        ex.run_frame().unwrap();
    }
    assert_eq!(ex.bind_groups_created(), 6);
    assert_eq!(read_target(&target), expected(&input, &buffer));
    // A rebuild binds every pass again.
    let plan = ex.plan().clone();
    ex.rebuild(&plan).unwrap();
    ex.run_frame().unwrap();
    assert_eq!(ex.bind_groups_created(), 12);
}
