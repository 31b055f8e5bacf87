//! Shared setup of the frame benches: the repository's default scene through the host graph
//! `graphs/frame.ron` on a frame driver, with a profile and a screen size.
#![allow(dead_code)]

use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::Gpu;
use std::path::PathBuf;

/// The repository root.
pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The default scene (`epigraph render` without `--scene`).
pub const SCENE: &str = "graphs/scenes/spot_colonnade.ron";

/// The device the plan of `profile` needs, and the spec of `variant` at `w` x `h`.
pub fn spec(variant: &str, profile: &str, [w, h]: [u32; 2]) -> FrameSpec {
    let root = repo();
    let variant = Variant::by_name(variant).unwrap_or_else(|e| panic!("{e}"));
    let profile = ParamSet::profile(&root.join("graphs/profiles.ron"), profile)
        .unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root, variant);
    spec.params = profile
        .with("screen.w", f64::from(w))
        .with("screen.h", f64::from(h));
    spec
}

/// A device for `spec` on the default scene, and a driver bound to it.
pub fn driver(spec: &FrameSpec) -> (Gpu, FrameDriver) {
    let scene = epigraph_scene::load(&repo().join(SCENE)).unwrap_or_else(|e| panic!("{e}"));
    let plan = spec.compile(&scene).unwrap_or_else(|e| panic!("{e}"));
    let gpu = open_gpu(plan.features).unwrap_or_else(|e| panic!("{e}"));
    let driver = FrameDriver::new(&gpu, &scene, spec).unwrap_or_else(|e| panic!("{e}"));
    (gpu, driver)
}
