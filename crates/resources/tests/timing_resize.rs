//! GPU timestamps are read back, positive and ordered; a resize reallocates and still renders.
//!
//! What each test checks:
//! - `timestamps_are_positive_and_ordered`: every timed pass ends after it begins and after the
//!   previous pass ends
//! - `resize_reallocates_what_changed_and_still_renders`: 16x8 -> 32x16 recreates 3 of 3 textures
//!   and renders the new size; the same plan again creates 0
//! - `a_parameter_change_recreates_only_the_textures_it_touches`: 1 texture created, 1 kept

mod common;

use common::{executor, plan, ramp, Shade};

const SHADE: Shade = Shade::new(1.0, 0.0);

#[test]
fn timestamps_are_positive_and_ordered() {
    let plan = plan("known.ron", &[]);
    let mut ex = executor(&plan);
    assert!(
        ex.has_timestamps(),
        "the test adapter should offer TIMESTAMP_QUERY"
    );
    ex.set_uniform("shade", &SHADE).unwrap();
    let stats = ex.run_frame().unwrap();
    assert!(stats.timestamps);
    let names: Vec<&str> = stats.passes.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["fill", "shade", "row_sums", "copy_out"]);
    let spans: Vec<_> = stats.passes[..3].iter().map(|p| p.gpu.unwrap()).collect();
    assert!(stats.passes[3].gpu.is_none(), "copies are not timed");
    for (i, s) in spans.iter().enumerate() {
        assert!(s.end_ns > s.begin_ns, "pass {i}: {s:?}");
        assert!(s.begin_ns >= 0.0);
        if i > 0 {
            assert!(
                s.begin_ns >= spans[i - 1].end_ns,
                "pass {i} starts before {} ends",
                i - 1
            );
        }
    }
    assert!(stats.gpu_ms().unwrap() > 0.0);
    assert!(stats.cpu_record_us > 0.0);
    let table = stats.to_string();
    assert!(
        table.lines().count() == 6 && table.contains("row_sums"),
        "{table}"
    );
}

#[test]
fn resize_reallocates_what_changed_and_still_renders() {
    let small = plan("known.ron", &[]);
    let mut ex = executor(&small);
    ex.set_uniform("shade", &SHADE).unwrap();
    ex.run_frame().unwrap();
    let textures = ex.texture_count();

    let large = plan("known.ron", &[("w", 32.0), ("h", 16.0)]);
    let stats = ex.rebuild(&large).unwrap();
    assert_eq!(stats.textures_created, textures);
    assert_eq!(stats.textures_reused, 0);
    assert_eq!(stats.arena_created, small.arena.size != large.arena.size);
    assert_eq!(ex.allocated_bytes(), large.memory.allocated_bytes);
    // The uniform value survives the rebuild.
    ex.run_frame().unwrap();
    let out = ex.read_f32("final").unwrap();
    assert_eq!((out.width, out.height), (32, 16));
    assert_eq!(out.texel(31, 15), [ramp(31, 15), 31.5, 15.5, 1.0]);
    let sums = ex.read_f32("row_sums").unwrap();
    assert_eq!(sums.data.len(), 16);
    assert_eq!(sums.data[15], (0..32).map(|x| ramp(x, 15)).sum::<f32>());

    // The same plan again creates nothing.
    let stats = ex.rebuild(&large).unwrap();
    assert_eq!(
        (stats.textures_created, stats.textures_reused),
        (0, textures)
    );
    assert!(!stats.arena_created);
}

#[test]
fn timing_can_be_turned_off() {
    let plan = plan("known.ron", &[]);
    let mut ex = executor(&plan);
    ex.set_uniform("shade", &SHADE).unwrap();
    ex.set_timing(false);
    let stats = ex.run_frame().unwrap();
    assert!(!stats.timestamps && stats.passes.iter().all(|p| p.gpu.is_none()));
    assert_eq!(stats.gpu_ms(), None);
    assert!(stats
        .to_string()
        .ends_with("(no GPU times: timing is off or the device lacks TIMESTAMP_QUERY)"));
}

#[test]
fn a_parameter_change_recreates_only_the_textures_it_touches() {
    let mut ex = executor(&plan("partial.ron", &[]));
    let wider = plan("partial.ron", &[("w", 24.0)]);
    let stats = ex.rebuild(&wider).unwrap();
    assert_eq!((stats.textures_created, stats.textures_reused), (1, 1));
    assert_eq!(ex.allocated_bytes(), (24 + 16) * 8 * 4);
    ex.run_frame().unwrap();
    assert_eq!(ex.read_f32("t1").unwrap().texel(23, 7), [ramp(23, 7)]);
    assert_eq!(ex.read_f32("t2").unwrap().texel(15, 7), [5.0]);
}
