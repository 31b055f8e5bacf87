//! Device selection: the adapter filter, and features the adapter lacks.
//!
//! What each test checks:
//! - `*`: an unmatched `EPIGRAPH_ADAPTER` lists the adapters; a missing feature is named by
//!   `Gpu::new` and `Executor::new`

mod common;

use common::{gpu, plan, shader_root};
use epigraph_resources::{Executor, Gpu, GpuError, GpuRequest};

/// A feature the test adapter does not have.
fn unsupported_feature() -> wgpu::Features {
    let have = gpu().adapter.features();
    wgpu::Features::all()
        .iter()
        .find(|f| !have.contains(*f))
        .expect("the adapter supports every feature")
}

#[test]
fn the_test_adapter_is_described_and_timed() {
    let g = gpu();
    println!("adapter: {g}");
    assert!(!g.info.name.is_empty());
    assert!(g.features.contains(wgpu::Features::FLOAT32_FILTERABLE));
    assert_eq!(g.limits, g.adapter.limits());
}

#[test]
fn a_filter_that_matches_nothing_lists_the_adapters() {
    let err = Gpu::new(&GpuRequest {
        adapter: Some("no-such-adapter".into()),
        ..Default::default()
    })
    .unwrap_err();
    assert!(matches!(err, GpuError::NoMatch { .. }));
    let text = err.to_string();
    assert!(
        text.starts_with("no adapter matches EPIGRAPH_ADAPTER=\"no-such-adapter\"; available: "),
        "{text}"
    );
    assert!(text.contains(&gpu().info.name), "{text}");
}

#[test]
fn a_missing_feature_is_named() {
    let feature = unsupported_feature();
    let name = feature.iter_names().next().unwrap().0.to_ascii_lowercase();
    let err = Gpu::new(&GpuRequest {
        features: feature,
        adapter: Some(gpu().info.name.clone()),
        ..Default::default()
    })
    .unwrap_err();
    assert_eq!(
        err.to_string(),
        format!(
            "adapter {:?} lacks features the graph needs: {name}",
            gpu().info.name
        )
    );
    let mut p = plan("known.ron", &[]);
    p.features |= feature;
    let err = Executor::new(gpu(), &p, &shader_root()).unwrap_err();
    assert_eq!(
        err.to_string(),
        format!("the device lacks features the graph needs: {name}")
    );
}
