//! What the plan and scene tests share: the repository root, a shipped scene by name and a
//! resource's placement in a plan.

use epigraph_graph::plan::{Placement, Plan};
use epigraph_scene::Scene;
use std::path::PathBuf;

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `graphs/scenes/NAME.ron`, loaded.
pub fn scene(name: &str) -> Scene {
    epigraph_scene::load(&root().join(format!("graphs/scenes/{name}.ron")))
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Where the plan put resource `name`.
#[allow(dead_code)] // not every test binary reads plans
pub fn placement(plan: &Plan, name: &str) -> Placement {
    plan.resources
        .iter()
        .find(|r| r.name == name)
        .unwrap_or_else(|| panic!("no resource `{name}`"))
        .placement
}
