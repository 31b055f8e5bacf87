//! The stability suite's outdoor cases at its tiny size on lavapipe: the valley's sun through
//! the horizon and behind the camera, a tower and a tower's shaft across the cascades'
//! splits, each over three sweep positions, held to the `lavapipe` profile's bounds with the
//! outdoor error bound (`stability::bounds::OUTDOOR_ERROR`); and that bound failing the
//! outdoor passes with their refinement off. Figures print with `--nocapture`.

mod stability_support;

use stability_support::settings;

use epigraph_frame::open_gpu;
use epigraph_frame::stability::bounds::OUTDOOR_ERROR;
use epigraph_frame::stability::report::{csv, failing, summary};
use epigraph_frame::stability::{run_cases, OUTDOOR_CASES};
use epigraph_resources::Gpu;
use std::time::Instant;

fn gpu() -> Gpu {
    open_gpu(wgpu::Features::FLOAT32_FILTERABLE | wgpu::Features::FLOAT32_BLENDABLE)
        .unwrap_or_else(|e| panic!("the stability suite needs an adapter (lavapipe): {e}"))
}

#[test]
fn every_outdoor_case_stays_finite_filled_close_and_steady() {
    let gpu = gpu();
    let s = settings(3);
    let mut started = Instant::now();
    let rows = run_cases(&gpu, &s, OUTDOOR_CASES, |case, run| {
        println!("{}: {:.1} s", case.name, started.elapsed().as_secs_f64());
        started = Instant::now();
        let worst = run.worst.as_ref().expect("a worst frame");
        assert_eq!((worst.variant.width, worst.variant.height), (96, 54));
        Ok(())
    })
    .unwrap_or_else(|e| panic!("{e}"));
    println!("{}", summary(&rows));
    println!("{}", csv(&rows));
    assert_eq!(rows.len(), 3 * OUTDOOR_CASES.len());
    // Each row is held to the outdoor error bound, under the profile's.
    assert!(rows.iter().all(|r| r.bounds.error == OUTDOOR_ERROR));
    let failed = failing(&rows);
    assert!(failed.is_empty(), "failing rows:\n{}", failed.join("\n"));
    // The brute force had light to compare against in every frame: at 1 degree below the
    // horizon too, where the valley lies in the planet's shadow and the sky alone is lit.
    assert!(rows
        .iter()
        .all(|r| r.figures.error.is_finite() && r.moved.error.is_finite() && r.temporal > 0.0));
    assert!(rows.iter().all(|r| r.figures.scale > 0.0));
}

/// With `refine_threshold` and `inscatter_threshold` at 1e9 neither a depth break nor a
/// jump of the coarse inscattering refines a slice: its samples interpolate across the
/// towers' and the ridges' silhouettes. Every case then reads an error over the outdoor bound
/// (0.028 to 0.070 against 0.02 over seven positions, docs/stability.md), under the
/// `lavapipe` profile's 0.08 and with every pixel finite and filled: the outdoor bound is
/// what catches it.
#[test]
fn the_outdoor_error_bound_fails_the_passes_without_refinement() {
    let gpu = gpu();
    let mut s = settings(1);
    s.params = s
        .params
        .with("refine_threshold", 1e9)
        .with("inscatter_threshold", 1e9);
    let rows = run_cases(&gpu, &s, OUTDOOR_CASES, |_, _| Ok(())).unwrap_or_else(|e| panic!("{e}"));
    println!("{}", csv(&rows));
    assert_eq!(rows.len(), OUTDOOR_CASES.len());
    for r in &rows {
        assert_eq!((r.non_finite(), r.unfilled()), (0, 0), "{}", r.case);
        let error = r.figures.error.max(r.moved.error);
        assert!(error > OUTDOOR_ERROR, "{}: error {error}", r.case);
        assert!(!r.pass(), "{}", r.case);
    }
}
