//! A pass that reads no resource and writes only history resources runs again only when its
//! uniform bytes change or the plan is rebuilt; its output stays for the passes reading it.

mod common;

use common::{executor, plan, Shade};

/// `out` of the cached graph for a shade block: (x + 10 y) * scale + offset + 0.5.
fn expected(shade: Shade) -> Vec<f32> {
    (0..2)
        .flat_map(|y| (0..8).map(move |x| (x + 10 * y) as f32 * shade.scale + shade.offset + 0.5))
        .collect()
}

#[test]
fn a_cached_pass_runs_when_its_uniforms_change_and_its_output_stays() {
    let plan = plan("cached.ron", &[]);
    let cached: Vec<bool> = plan.passes.iter().map(|p| p.cached).collect();
    assert_eq!(
        cached,
        [true, false],
        "build_table reads nothing, writes history"
    );
    let mut ex = executor(&plan);
    let (first, second) = (Shade::new(2.0, 1.0), Shade::new(3.0, -4.0));
    ex.set_uniform("shade", &first).unwrap();
    let ran = |ex: &mut epigraph_resources::Executor| {
        let stats = ex.run_frame().unwrap();
        let out = ex.read_f32("out").unwrap().data;
        (
            !ex.skipped(0),
            ex.skipped(1),
            stats.passes[0].cpu_record_us > 0.0,
            out,
        )
    };
    assert_eq!(
        ran(&mut ex),
        (true, false, true, expected(first)),
        "frame 1 builds"
    );
    assert_eq!(
        ran(&mut ex),
        (false, false, false, expected(first)),
        "frame 2 reuses"
    );
    // The same bytes again change nothing; new bytes rebuild the table.
    ex.set_uniform("shade", &first).unwrap();
    assert!(!ran(&mut ex).0, "unchanged bytes");
    ex.set_uniform("shade", &second).unwrap();
    assert_eq!(
        ran(&mut ex),
        (true, false, true, expected(second)),
        "new uniform"
    );
    assert!(!ran(&mut ex).0, "unchanged since");
    // A rebuild recreates what it must: the table is built again.
    ex.rebuild(&plan).unwrap();
    assert_eq!(
        ran(&mut ex),
        (true, false, true, expected(second)),
        "after rebuild"
    );
    // Isolated frames skip it too.
    let isolated = ex.run_frame_isolated().unwrap();
    assert!(ex.skipped(0) && isolated.passes[0].wall_ms.is_none());
    assert!(isolated.passes[1].wall_ms.is_some_and(|w| w > 0.0));
    assert_eq!(ex.read_f32("out").unwrap().data, expected(second));
}

#[test]
fn a_table_built_from_a_cached_table_runs_when_that_table_or_its_own_uniforms_change() {
    let plan = plan("cached_chain.ron", &[]);
    let cached: Vec<bool> = plan.passes.iter().map(|p| p.cached).collect();
    assert_eq!(
        cached,
        [true, true, false],
        "the second table reads only the first"
    );
    let mut ex = executor(&plan);
    let (shade, tint) = (Shade::new(2.0, 1.0), Shade::new(10.0, 0.25));
    ex.set_uniform("shade", &shade).unwrap();
    ex.set_uniform("tint", &tint).unwrap();
    let ran = |ex: &mut epigraph_resources::Executor| {
        ex.run_frame().unwrap();
        let out = ex.read_f32("out").unwrap().data;
        ([!ex.skipped(0), !ex.skipped(1), !ex.skipped(2)], out)
    };
    let expected = |shade: Shade, tint: Shade| -> Vec<f32> {
        expected(shade)
            .iter()
            .map(|t| (t - 0.5) * tint.scale + tint.offset + 0.5)
            .collect()
    };
    assert_eq!(ran(&mut ex), ([true, true, true], expected(shade, tint)));
    assert_eq!(ran(&mut ex), ([false, false, true], expected(shade, tint)));
    // The first table's input rebuilds both; the second's own input rebuilds it alone.
    let shade = Shade::new(-1.0, 3.0);
    ex.set_uniform("shade", &shade).unwrap();
    assert_eq!(ran(&mut ex), ([true, true, true], expected(shade, tint)));
    let tint = Shade::new(0.5, -2.0);
    ex.set_uniform("tint", &tint).unwrap();
    assert_eq!(ran(&mut ex), ([false, true, true], expected(shade, tint)));
    assert_eq!(ran(&mut ex), ([false, false, true], expected(shade, tint)));
}
