//! What `FrameSpec::compile` refuses of the overrides before the variant's switches and the
//! scene's facts are laid over them, and what it still takes; no device needed.

use epigraph_frame::{FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_scene::Scene;
use std::path::{Path, PathBuf};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn colonnade() -> Scene {
    epigraph_scene::load(&repo().join("graphs/scenes/spot_colonnade.ron"))
        .unwrap_or_else(|e| panic!("{e}"))
}

fn spec(variant: &str, sets: &[&str]) -> FrameSpec {
    let mut params = ParamSet::default();
    for s in sets {
        params.parse_set(s).unwrap_or_else(|e| panic!("{e}"));
    }
    FrameSpec {
        params,
        ..FrameSpec::new(&repo(), Variant::by_name(variant).expect("a variant"))
    }
}

/// The one error compiling `sets` under `variant` gives.
fn refused(variant: &str, sets: &[&str]) -> String {
    let err = spec(variant, sets)
        .compile(&colonnade())
        .expect_err("refused")
        .to_string();
    assert_eq!(err.lines().count(), 1, "{err}");
    err
}

#[test]
fn switches_out_of_range_are_refused_where_the_variant_replaces_them() {
    for (set, start) in [
        ("use_trees=-1", "--set:1:1: parameter `use_trees` is -1 (set): expected a whole number from 0 to 1"),
        ("use_trees=3.5", "--set:1:1: parameter `use_trees` is 3.5 (set): expected a whole number from 0 to 1"),
        ("method=1e9", "--set:1:1: parameter `method` is 1000000000 (set): expected a whole number from 0 to 2"),
    ] {
        for variant in ["epipolar", "froxel", "brute_force"] {
            let err = refused(variant, &[set]);
            assert!(err.starts_with(start), "{variant} {set}: {err}");
        }
    }
}

#[test]
fn values_inside_the_ranges_compile() {
    let scene = colonnade();
    let plan = spec("epipolar", &["use_trees=1", "slices=64"])
        .compile(&scene)
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(plan.params["use_trees"], 1.0);
    assert_eq!(plan.params["slices"], 64.0);
    // A switch the variant leaves alone is the user's: the froxel grid's variant and the trees.
    let plan = spec("froxel", &["use_trees=0", "method=1"])
        .compile(&scene)
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        (plan.params["use_trees"], plan.params["method"]),
        (0.0, 1.0)
    );
}

#[test]
fn a_variant_switch_overridden_to_another_value_names_the_variants_that_set_it() {
    let err = refused("epipolar", &["method=2"]);
    assert_eq!(
        err,
        "--set:1:1: `method` is set by the variant `epipolar` (to 0): overriding it to 2 would \
         not reach the frame; pick the variant march, march_half, march_jittered instead"
    );
    let err = refused("epipolar", &["scene_meshes=1"]);
    assert!(
        err.contains("`scene_meshes` is set by the scene (to 0"),
        "{err}"
    );
}
