//! Indirect dispatch reads arguments a previous pass wrote into the arena, and one dispatch
//! reads one arena buffer while writing another.
//!
//! What each test checks:
//! - `indirect_dispatch_runs_the_written_group_count`: arguments written on the GPU dispatch 3
//!   groups; a read-only + read-write arena dispatch sums to 78

mod common;

use common::{executor, plan};

#[test]
fn indirect_dispatch_runs_the_written_group_count() {
    let plan = plan("dispatch.ron", &[]);
    let mut ex = executor(&plan);
    assert_eq!(ex.allocated_bytes(), plan.memory.allocated_bytes);
    let in_arena = |name: &str| {
        let r = plan.resources.iter().find(|r| r.name == name).unwrap();
        matches!(r.placement, epigraph_graph::plan::Placement::Arena(_))
    };
    assert!(in_arena("args") && in_arena("marks") && in_arena("total"));
    ex.run_frame().unwrap();
    let marks = ex.read_f32("marks").unwrap();
    // Three groups of four threads: marks 1..=12, the last four untouched.
    let expected: Vec<f32> = (1..=16)
        .map(|i| if i <= 12 { i as f32 } else { 0.0 })
        .collect();
    assert_eq!(marks.data, expected);
    let total = ex.read_f32("total").unwrap();
    assert_eq!(total.data, [78.0, 0.0, 0.0, 0.0]);
}
