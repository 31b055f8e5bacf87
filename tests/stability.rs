//! The stability suite at a tiny size on lavapipe: every case of TECHNIQUE.md section 7 over
//! three sweep positions, held to the `lavapipe` profile's bounds.

use epigraph_graph::ParamSet;
use epigraph_passes_scatter::frame::{open_gpu, Variant};
use epigraph_passes_scatter::stability::report::{csv, summary};
use epigraph_passes_scatter::stability::{bounds, run_case, Settings, CASES};
use std::path::PathBuf;

fn settings() -> Settings {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let size = [96, 54];
    let params = ParamSet::profile(&root.join("graphs/profiles.ron"), "lavapipe")
        .unwrap_or_else(|e| panic!("{e}"))
        .with("screen.w", f64::from(size[0]))
        .with("screen.h", f64::from(size[1]));
    Settings {
        root,
        variant: Variant::by_name("epipolar").unwrap_or_else(|e| panic!("{e}")),
        params,
        size,
        positions: 3,
        bounds: bounds::for_profile("lavapipe"),
    }
}

#[test]
fn every_case_stays_finite_filled_close_and_steady() {
    let gpu = open_gpu(wgpu::Features::FLOAT32_FILTERABLE)
        .unwrap_or_else(|e| panic!("the stability suite needs an adapter (lavapipe): {e}"));
    let s = settings();
    let mut rows = Vec::new();
    for case in CASES {
        let run = run_case(&gpu, case, &s).unwrap_or_else(|e| panic!("{}: {e}", case.name));
        let worst = run.worst.expect("a worst frame");
        assert_eq!((worst.variant.width, worst.variant.height), (96, 54));
        rows.extend(run.rows);
    }
    println!("{}", summary(&rows));
    assert_eq!(rows.len(), 3 * CASES.len());
    let failed: Vec<String> = csv(&rows)
        .lines()
        .filter(|l| l.ends_with(",false"))
        .map(str::to_owned)
        .collect();
    assert!(failed.is_empty(), "failing rows:\n{}", failed.join("\n"));
    // The brute-force reference had light to compare against in every frame.
    assert!(rows
        .iter()
        .all(|r| r.figures.error.is_finite() && r.temporal > 0.0));
}
