//! A scene with nothing to shadow its light compiles to a frame without shadows: for every
//! profile and both epipolar variants, no shadow map, no min/max tree, no epipolar sample or
//! march resource and none of their passes, one unshadowed pass instead; the colonnade keeps
//! them all. The froxel grid and the march light the medium without a shadow map there. With `epigraph render --profile balanced` (640 x 360) the plan's bytes are
//! exactly its three screen textures and the point-light table. Pure compilation, no GPU.

mod plan_support;

use epigraph_frame::scene_inputs::{check_scene_overrides, scene_params};
use epigraph_frame::{FrameSpec, Variant};
use epigraph_graph::plan::{Placement, Plan, Role};
use epigraph_graph::{load_and_compile, ParamSet};
use epigraph_scene::Scene;
use plan_support::{placement, root, scene};
use std::path::PathBuf;

/// (scene, its unshadowed pass)
const UNSHADOWED: [(&str, &str); 3] = [
    ("unshadowed_point", "scatter/unshadowed_point"),
    ("unshadowed_spot", "scatter/unshadowed_point"),
    ("unshadowed_directional", "scatter/unshadowed_directional"),
];

/// What only a shadowed frame has: the shadow map, the trees, the march and its sampling.
const SHADOW_RESOURCES: [&str; 10] = [
    "shadow_map",
    "scatter/min_max_tree_a",
    "scatter/min_max_tree_b",
    "scatter/slice_uv",
    "scatter/march_args",
    "scatter/march_list",
    "scatter/initial_inscatter",
    "scatter/coordinates",
    "scatter/epipolar_z",
    "scatter/fixup_list",
];

/// (variant of another method, its pass that lights the medium without a shadow map)
const PEERS_UNSHADOWED: [(&str, &str); 5] = [
    ("froxel", "froxel/froxel_inject_unshadowed"),
    (
        "froxel_temporal",
        "froxel/froxel_inject_unshadowed_jittered",
    ),
    ("march", "march/march_full_unshadowed"),
    ("march_half", "march/march_half_unshadowed"),
    ("march_jittered", "march/march_full_unshadowed"),
];

/// `epigraph render`'s screen when neither `--size` nor the profile sets one.
const RENDER_SCREEN: [u32; 2] = [640, 360];

fn profiles() -> PathBuf {
    root().join("graphs/profiles.ron")
}

/// The plan `epigraph render --variant VARIANT --profile PROFILE` compiles for `scene`.
fn plan(scene: &Scene, variant: &str, profile: &str) -> Plan {
    let variant = Variant::by_name(variant).unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), variant);
    spec.params = ParamSet::profile(&profiles(), profile).unwrap_or_else(|e| panic!("{e}"));
    spec.compile(scene).unwrap_or_else(|e| panic!("{e}"))
}

fn live_passes(plan: &Plan) -> Vec<&str> {
    plan.passes.iter().map(|p| p.name.as_str()).collect()
}

fn is_shadow_pass(name: &str) -> bool {
    name == "shadow_map"
        || name == "shadow_map_cleared"
        || name.contains("min_max")
        || name.contains("ray_march")
        || name.contains("fixup")
        || name.starts_with("scatter/tree_levels/")
}

#[test]
fn an_unshadowed_scene_plans_no_shadow_map_trees_or_march_in_any_profile() {
    let names = ParamSet::profile_names(&profiles()).unwrap_or_else(|e| panic!("{e}"));
    // Six quality profiles, three froxel grids, three march step counts and the outdoor
    // chapter's six rows (which set the same sampling parameters).
    assert_eq!(names.len(), 18, "{names:?}");
    for (name, pass) in UNSHADOWED {
        let s = scene(name);
        for profile in &names {
            for variant in ["epipolar", "epipolar_no_trees"] {
                let p = plan(&s, variant, profile);
                let at = format!("{name} / {variant} / {profile}");
                for r in SHADOW_RESOURCES {
                    assert_eq!(placement(&p, r), Placement::Unused, "{at}: {r}");
                }
                let shadowed: Vec<&str> = live_passes(&p)
                    .into_iter()
                    .filter(|n| is_shadow_pass(n))
                    .collect();
                assert_eq!(shadowed, Vec::<&str>::new(), "{at}");
                let scatter: Vec<&str> = live_passes(&p)
                    .into_iter()
                    .filter(|n| n.starts_with("scatter/"))
                    .collect();
                assert_eq!(scatter, [pass], "{at}");
                // Every resource of the subgraph of its own is culled with the passes.
                let own: Vec<&str> = p
                    .resources
                    .iter()
                    .filter(|r| r.name.starts_with("scatter/") && r.role != Role::Import)
                    .filter(|r| r.placement != Placement::Unused)
                    .map(|r| r.name.as_str())
                    .collect();
                assert_eq!(own, Vec::<&str>::new(), "{at}");
            }
        }
    }
}

#[test]
fn the_colonnade_still_plans_its_shadow_map_trees_and_march() {
    let names = ParamSet::profile_names(&profiles()).unwrap_or_else(|e| panic!("{e}"));
    let s = scene("spot_colonnade");
    for profile in &names {
        let p = plan(&s, "epipolar", profile);
        for r in SHADOW_RESOURCES {
            assert_ne!(placement(&p, r), Placement::Unused, "{profile}: {r}");
        }
        let live = live_passes(&p);
        for pass in [
            "shadow_map",
            "scatter/min_max_init",
            "scatter/ray_march_point_trees",
            "scatter/fixup_point",
            "scatter/unwarp",
        ] {
            assert!(live.contains(&pass), "{profile}: `{pass}` is not live");
        }
        assert!(!live.iter().any(|n| n.contains("unshadowed")), "{profile}");
    }
}

#[test]
fn the_brute_force_reference_marches_an_empty_shadow_map() {
    let p = plan(&scene("unshadowed_spot"), "brute_force", "balanced");
    let live = live_passes(&p);
    assert!(live.contains(&"shadow_map_cleared"), "{live:?}");
    assert!(live.contains(&"brute/brute_force_point"), "{live:?}");
    assert!(!live.contains(&"shadow_map"), "{live:?}");
    assert_ne!(placement(&p, "shadow_map"), Placement::Unused);
}

#[test]
fn the_froxel_grid_and_the_march_read_no_shadow_map_where_nothing_casts_one() {
    let names = ParamSet::profile_names(&profiles()).unwrap_or_else(|e| panic!("{e}"));
    for (name, _) in UNSHADOWED {
        let s = scene(name);
        for profile in &names {
            for (variant, pass) in PEERS_UNSHADOWED {
                let p = plan(&s, variant, profile);
                let at = format!("{name} / {variant} / {profile}");
                assert_eq!(placement(&p, "shadow_map"), Placement::Unused, "{at}");
                let live = live_passes(&p);
                assert!(live.contains(&pass), "{at}: {live:?}");
                assert!(!live.iter().any(|n| n.starts_with("shadow_map")), "{at}");
            }
        }
    }
    // The colonnade's grid and march still read its shadow map.
    let colonnade = scene("spot_colonnade");
    for (variant, pass) in PEERS_UNSHADOWED {
        let p = plan(&colonnade, variant, "balanced");
        assert_ne!(placement(&p, "shadow_map"), Placement::Unused, "{variant}");
        assert!(!live_passes(&p).contains(&pass), "{variant}");
    }
}

#[test]
fn the_froxel_grid_and_the_march_save_exactly_the_shadow_map() {
    // balanced: a 2048^2 depth32float map.
    let map = 2048 * 2048 * 4;
    for (name, _) in UNSHADOWED {
        let s = scene(name);
        for (variant, _) in PEERS_UNSHADOWED {
            let after = balanced_bytes_of(variant, &s, None);
            let before = balanced_bytes_of(variant, &s, Some(1.0));
            println!(
                "{name} {variant}: {before} B ({:.2} MiB) with a shadow map, {after} B \
                 ({:.2} MiB) without",
                mib(before),
                mib(after)
            );
            assert_eq!(before - after, map, "{name} / {variant}");
        }
    }
}

/// Bytes of `scene`'s balanced plan at `epigraph render`'s screen, and with the scene fact forced to
/// 1 (what every scene compiled to before the fact existed), bypassing the override check.
fn balanced_bytes(scene: &Scene, shadow_casters: Option<f64>) -> u64 {
    balanced_bytes_of("epipolar", scene, shadow_casters)
}

/// [`balanced_bytes`] of `variant`.
fn balanced_bytes_of(variant: &str, scene: &Scene, shadow_casters: Option<f64>) -> u64 {
    let mut params = ParamSet::profile(&profiles(), "balanced")
        .unwrap_or_else(|e| panic!("{e}"))
        .merged(&Variant::by_name(variant).unwrap().overrides());
    params = scene_params(scene, RENDER_SCREEN, ParamSet::default()).merged(&params);
    if let Some(v) = shadow_casters {
        params = params.with("shadow_casters", v);
    }
    load_and_compile(&root().join("graphs/frame.ron"), &params)
        .unwrap_or_else(|e| panic!("{e}"))
        .memory
        .allocated_bytes
}

fn mib(bytes: u64) -> f64 {
    bytes as f64 / (1024.0 * 1024.0)
}

#[test]
fn balanced_memory_of_the_unshadowed_scenes_against_the_colonnade() {
    let [w, h] = RENDER_SCREEN.map(u64::from);
    // camera depth (depth32float), scene radiance and scattered (rgba16float), the 512^2
    // rgba32float table for point and spot lights; the back buffer is the host's.
    let screen = w * h * (4 + 8 + 8);
    let table = 512 * 512 * 16;
    let colonnade = balanced_bytes(&scene("spot_colonnade"), None);
    println!("spot_colonnade: {colonnade} B ({:.2} MiB)", mib(colonnade));
    for (name, pass) in UNSHADOWED {
        let s = scene(name);
        let after = balanced_bytes(&s, None);
        let before = balanced_bytes(&s, Some(1.0));
        println!(
            "{name}: {before} B ({:.2} MiB) with the shadowed pipeline, {after} B ({:.2} MiB) without",
            mib(before),
            mib(after)
        );
        let point = pass.ends_with("point");
        assert_eq!(after, screen + if point { table } else { 0 }, "{name}");
        if point {
            // The same light kind and profile: the shadowed frame was the colonnade's.
            assert_eq!(before, colonnade, "{name}");
        }
        // The 2048^2 depth32float shadow map alone is more than the whole unshadowed frame.
        assert!(before - after > 2048 * 2048 * 4, "{name}");
    }
}

#[test]
fn the_scene_decides_the_shadow_casters_fact() {
    let s = scene("unshadowed_point");
    let set = |v: f64| ParamSet::default().with("shadow_casters", v);
    assert!(check_scene_overrides(&s, &set(0.0)).is_ok());
    let err = check_scene_overrides(&s, &set(1.0))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("`shadow_casters` is set by the scene (to 0)"),
        "{err}"
    );
    let colonnade = scene("spot_colonnade");
    assert!(check_scene_overrides(&colonnade, &set(0.0)).is_err());
}
