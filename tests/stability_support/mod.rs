//! What the stability suite's tests share: the suite's settings at its tiny size on lavapipe.

use epigraph_frame::stability::{bounds, Settings};
use epigraph_frame::Variant;
use epigraph_graph::ParamSet;
use std::path::PathBuf;

/// The epipolar variant at 96x54 with the `lavapipe` profile and its bounds, `positions`
/// sweep positions a case.
pub fn settings(positions: usize) -> Settings {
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
        positions,
        bounds: bounds::for_profile("lavapipe"),
    }
}
