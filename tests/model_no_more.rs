//! A frame models no more than its scene needs: the plans compiled from `graphs/frame.ron`
//! with each shipped scene's parameters allocate no point-light table for a sun, no
//! light-colour texture without stained glass, and cull the passes the scene does not run
//! (the scenes nothing shadows: `tests/unshadowed_plan.rs`).
//! Pure compilation, no GPU.

mod plan_support;

use epigraph_frame::scene_inputs::scene_params;
use epigraph_graph::plan::{CullReason, Placement, Plan};
use epigraph_graph::{load_and_compile, ParamSet};
use epigraph_scene::Scene;
use plan_support::{placement, root, scene};

const SCREEN: [u32; 2] = [256, 144];

/// (scene, light kind, stained glass): the scenes whose light something shadows.
const SCENES: [(&str, &str, bool); 7] = [
    ("spot_colonnade", "point", false),
    ("sun_occluders", "directional", false),
    ("point_room", "point", false),
    ("stained_glass", "point", true),
    ("unshadowed_directional_floor", "directional", false),
    ("unshadowed_point_floor", "point", false),
    ("unshadowed_spot_floor", "point", false),
];

/// (scene, light kind): nothing shadows the light, so no shadow map or march.
const UNSHADOWED: [(&str, &str); 3] = [
    ("unshadowed_directional", "directional"),
    ("unshadowed_point", "point"),
    ("unshadowed_spot", "point"),
];

fn plan(scene: &Scene, overrides: &ParamSet) -> Plan {
    let params = scene_params(scene, SCREEN, ParamSet::default()).merged(overrides);
    load_and_compile(&root().join("graphs/frame.ron"), &params).unwrap_or_else(|e| panic!("{e}"))
}

fn live(plan: &Plan) -> Vec<&str> {
    plan.passes.iter().map(|p| p.name.as_str()).collect()
}

fn live_with(plan: &Plan, prefix: &str) -> Vec<String> {
    live(plan)
        .into_iter()
        .filter(|n| n.starts_with(prefix))
        .map(String::from)
        .collect()
}

fn culled_disabled(plan: &Plan, name: &str) -> bool {
    plan.culled
        .iter()
        .any(|c| c.name == name && matches!(c.reason, CullReason::Disabled { .. }))
}

#[test]
fn each_scene_runs_exactly_its_light_kind_and_colour_variant() {
    for (name, kind, glass) in SCENES {
        let p = plan(&scene(name), &ParamSet::default());
        let suffix = if glass { "_colored" } else { "" };
        assert_eq!(
            live_with(&p, "scatter/ray_march_"),
            [format!("scatter/ray_march_{kind}_trees{suffix}")],
            "{name}"
        );
        assert_eq!(
            live_with(&p, "scatter/fixup_"),
            [format!("scatter/fixup_{kind}{suffix}")],
            "{name}"
        );
        // The reference's passes are culled, and with them nothing of brute_force.ron is live.
        assert_eq!(live_with(&p, "brute/"), Vec::<String>::new(), "{name}");
        assert_eq!(
            placement(&p, "scattered_brute"),
            Placement::Unused,
            "{name}"
        );
    }
}

#[test]
fn a_directional_scene_holds_no_point_light_table() {
    let all = SCENES.iter().map(|&(n, k, _)| (n, k)).chain(UNSHADOWED);
    for (name, kind) in all {
        let s = scene(name);
        let p = plan(&s, &ParamSet::default());
        let table_live = placement(&p, "point_light_table") != Placement::Unused;
        assert_eq!(table_live, kind == "point", "{name}: table placement");
        assert_eq!(
            culled_disabled(&p, "point_light_table"),
            kind == "directional",
            "{name}"
        );
        if kind == "directional" {
            // The same scene lit by a point light costs exactly the 512^2 rgba32float table.
            let point = ParamSet::default()
                .with("point_light", 1.0)
                .with("directional_light", 0.0);
            let q = plan(&s, &point);
            assert_eq!(
                q.memory.requested_bytes - p.memory.requested_bytes,
                512 * 512 * 16,
                "{name}"
            );
        }
    }
}

#[test]
fn a_scene_without_stained_glass_allocates_no_light_colour_texture() {
    for (name, _, glass) in SCENES {
        let s = scene(name);
        let p = plan(&s, &ParamSet::default());
        assert_eq!(
            placement(&p, "light_color") != Placement::Unused,
            glass,
            "{name}"
        );
        assert_eq!(culled_disabled(&p, "light_color"), !glass, "{name}");
        if !glass {
            // Forcing the shafts on adds exactly the shadow-map-sized rgba8unorm texture.
            let q = plan(&s, &ParamSet::default().with("colored_shafts", 1.0));
            let texels = u64::from(s.shadow_size) * u64::from(s.shadow_size);
            assert_eq!(
                q.memory.requested_bytes - p.memory.requested_bytes,
                texels * 4,
                "{name}"
            );
        }
    }
}

#[test]
fn without_trees_no_tree_is_built_or_allocated() {
    let p = plan(
        &scene("spot_colonnade"),
        &ParamSet::default().with("use_trees", 0.0),
    );
    // The plain march steps the same slice texels, so the slice UV stays.
    assert!(live(&p).contains(&"scatter/slice_uv"));
    for pass in ["scatter/min_max_init", "scatter/tree_levels/min_max_levels"] {
        assert!(culled_disabled(&p, pass), "{pass} is not culled");
    }
    assert!(
        live_with(&p, "scatter/tree_levels/").is_empty(),
        "no build of the coarser levels runs"
    );
    for texture in ["scatter/min_max_tree_a", "scatter/min_max_tree_b"] {
        assert_eq!(placement(&p, texture), Placement::Unused, "{texture}");
    }
    assert_eq!(
        live_with(&p, "scatter/ray_march_"),
        ["scatter/ray_march_point"]
    );
}

#[test]
fn the_reference_culls_every_epipolar_pass_and_resource() {
    let p = plan(
        &scene("sun_occluders"),
        &ParamSet::default().with("brute_force", 1.0),
    );
    assert_eq!(live_with(&p, "scatter/"), Vec::<String>::new());
    assert_eq!(live_with(&p, "brute/"), ["brute/brute_force_directional"]);
    let epipolar_live: Vec<&str> = p
        .resources
        .iter()
        .filter(|r| r.name.starts_with("scatter/") && r.placement != Placement::Unused)
        .map(|r| r.name.as_str())
        .collect();
    assert_eq!(epipolar_live, Vec::<&str>::new());
    assert_eq!(placement(&p, "scattered_epipolar"), Placement::Unused);
    assert_eq!(placement(&p, "point_light_table"), Placement::Unused);
}

#[test]
fn an_unshadowed_scene_allocates_no_light_colour_texture_even_when_forced() {
    for (name, _) in UNSHADOWED {
        let s = scene(name);
        let p = plan(&s, &ParamSet::default());
        assert_eq!(placement(&p, "light_color"), Placement::Unused, "{name}");
        // Forced on, the light-colour pass has no consumer: nothing marches the glass.
        let q = plan(&s, &ParamSet::default().with("colored_shafts", 1.0));
        assert_eq!(placement(&q, "light_color"), Placement::Unused, "{name}");
        assert_eq!(q.memory.requested_bytes, p.memory.requested_bytes, "{name}");
    }
}
