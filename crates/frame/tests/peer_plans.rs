//! Plans of the froxel and march variants of `graphs/frame.ron` (pure compilation, no GPU):
//! only the chosen method's passes and resources are live, and the froxel grid allocates
//! exactly the bytes its dimensions and formats give.

use epigraph_frame::{FrameSpec, Variant};
use epigraph_graph::plan::{Placement, Plan};
use epigraph_graph::{load_and_compile, ParamSet};
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn profile(name: &str) -> ParamSet {
    ParamSet::profile(&root().join("graphs/profiles.ron"), name).unwrap_or_else(|e| panic!("{e}"))
}

fn host_plan(scene: &str, variant: &str, params: ParamSet) -> Plan {
    let scene = epigraph_scene::load(&root().join(format!("graphs/scenes/{scene}.ron")))
        .unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), Variant::by_name(variant).expect("variant"));
    spec.params = params;
    spec.compile(&scene).unwrap_or_else(|e| panic!("{e}"))
}

fn placement(plan: &Plan, name: &str) -> Placement {
    plan.resource(name)
        .unwrap_or_else(|| panic!("no resource `{name}`"))
        .placement
}

fn live_subgraphs(plan: &Plan) -> Vec<&str> {
    let mut prefixes: Vec<&str> = plan
        .passes
        .iter()
        .filter_map(|p| p.name.split_once('/').map(|(prefix, _)| prefix))
        .collect();
    prefixes.dedup();
    prefixes
}

#[test]
fn the_froxel_grid_allocates_its_cells_and_the_screen_exactly() {
    // 130 x 70 pixels in 16-pixel cells: 9 x 5 cells (the last ones reach past the screen).
    let set = profile("froxel_16x64")
        .with("screen.w", 130.0)
        .with("screen.h", 70.0);
    let plan =
        load_and_compile(&root().join("graphs/froxel.ron"), &set).unwrap_or_else(|e| panic!("{e}"));
    let cells = 9 * 5 * 64;
    // Two rgba16float volumes (8 bytes a cell) and the rgba16float screen; the camera depth,
    // shadow map, scene radiance and light colour are imports.
    let expected = 2 * cells * 8 + 130 * 70 * 8;
    assert_eq!(plan.memory.requested_bytes, expected);
    assert_eq!(plan.memory.allocated_bytes, expected);
    for name in ["froxel_density", "froxel_integrated"] {
        assert_eq!(
            plan.resource(name).expect("volume").bytes,
            cells * 8,
            "{name}"
        );
    }
}

#[test]
fn the_froxel_variant_runs_only_the_froxel_subgraph() {
    let set = profile("froxel_8x128")
        .with("screen.w", 64.0)
        .with("screen.h", 36.0);
    let plan = host_plan("spot_colonnade", "froxel", set.clone());
    assert_eq!(live_subgraphs(&plan), ["froxel"]);
    for unused in ["scattered_epipolar", "scattered_brute", "scattered_march"] {
        assert_eq!(placement(&plan, unused), Placement::Unused, "{unused}");
    }
    // 8 x 5 cells x 128 slices, two volumes of 8 bytes a cell.
    let volume = plan
        .resource("froxel/froxel_density")
        .expect("volume")
        .bytes;
    assert_eq!(volume, 8 * 5 * 128 * 8);
    // Against the epipolar frame the host's own resources are the same: the difference is
    // the froxel subgraph's textures less whatever epipolar sampling allocated.
    let froxel_bytes: u64 = plan
        .resources
        .iter()
        .filter(|r| r.name.starts_with("froxel/") && r.placement != Placement::Unused)
        .map(|r| r.bytes)
        .sum();
    assert_eq!(froxel_bytes, 2 * volume);
    // No stained glass here: the colour-tinted injection is culled.
    assert!(plan.passes.iter().any(|p| p.name == "froxel/froxel_inject"));
    let glass = host_plan("stained_glass", "froxel", set);
    assert!(glass
        .passes
        .iter()
        .any(|p| p.name == "froxel/froxel_inject_colored"));
}

#[test]
fn the_march_variants_run_only_their_passes() {
    let set = profile("march_64")
        .with("screen.w", 65.0)
        .with("screen.h", 37.0);
    let full = host_plan("spot_colonnade", "march", set.clone());
    assert_eq!(live_subgraphs(&full), ["march"]);
    assert_eq!(placement(&full, "march/march_half"), Placement::Unused);
    let half = host_plan("spot_colonnade", "march_half", set);
    assert_eq!(live_subgraphs(&half), ["march"]);
    let names: Vec<&str> = half.passes.iter().map(|p| p.name.as_str()).collect();
    assert!(names.contains(&"march/march_half") && names.contains(&"march/march_upsample"));
    // ceil(65 / 2) x ceil(37 / 2) texels of rgba32float.
    assert_eq!(
        half.resource("march/march_half").expect("half").bytes,
        33 * 19 * 16
    );
}
