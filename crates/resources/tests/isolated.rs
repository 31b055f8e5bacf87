//! Isolated frames (each pass submitted and waited for alone): one positive wall time per
//! pass summing to the frame's, and the same output as a whole frame, indirect dispatch
//! included.

mod common;

use common::{executor, plan, Shade};

const SHADE: Shade = Shade::new(2.0, 0.5);

/// Runs `graph` on a fresh executor as a whole frame and on another isolated, and returns
/// the isolated stats after checking that every `outputs` resource reads back the same.
fn same_output(graph: &str, outputs: &[&str]) -> epigraph_resources::FrameStats {
    let plan = plan(graph, &[]);
    let (mut whole, mut isolated) = (executor(&plan), executor(&plan));
    for ex in [&mut whole, &mut isolated] {
        if ex.uniform_size("shade").is_some() {
            ex.set_uniform("shade", &SHADE).unwrap();
        }
    }
    let frame = whole.run_frame().unwrap();
    assert!(frame.wall_ms > 0.0, "{}", frame.wall_ms);
    assert!(frame.passes.iter().all(|p| p.wall_ms.is_none()));
    // Fresh executors: a pass the isolated frame skipped would leave zeros behind.
    let stats = isolated.run_frame_isolated().unwrap();
    for name in outputs {
        let (a, b) = (
            whole.read_f32(name).unwrap(),
            isolated.read_f32(name).unwrap(),
        );
        assert!(a.data.iter().any(|&v| v != 0.0), "{graph}: {name} is blank");
        assert_eq!(a.data, b.data, "{graph}: {name} differs");
    }
    stats
}

#[test]
fn isolated_frames_time_each_pass_and_render_the_same() {
    let stats = same_output("known.ron", &["final", "row_sums"]);
    let names: Vec<&str> = stats.passes.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["fill", "shade", "row_sums", "copy_out"]);
    let walls: Vec<f64> = stats.passes.iter().filter_map(|p| p.wall_ms).collect();
    assert_eq!(walls.len(), 4, "{stats:?}");
    assert!(walls.iter().all(|&w| w > 0.0), "{walls:?}");
    assert_eq!(stats.wall_ms, walls.iter().sum::<f64>());
    assert!(!stats.timestamps && stats.gpu_ms().is_none());
    assert!(stats.passes.iter().all(|p| p.gpu.is_none()));
}

#[test]
fn isolated_indirect_dispatch_reads_the_arguments_an_earlier_submit_wrote() {
    let stats = same_output("dispatch.ron", &["marks", "total"]);
    assert!(stats
        .passes
        .iter()
        .all(|p| p.wall_ms.is_some_and(|w| w > 0.0)));
}
