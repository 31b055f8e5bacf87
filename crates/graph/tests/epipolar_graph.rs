//! The technique graph: memory figures against a hand computation, variants, truncation.

use epigraph_graph::plan::{Placement, Plan, Role};
use epigraph_graph::{load, load_and_compile, load_str, ParamSet};
use std::path::{Path, PathBuf};

mod epipolar_bytes;

use epipolar_bytes::{aliased_arena_bytes, buffer_bytes, texture_bytes, total, without, Extents};

fn graph(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../graphs")
        .join(name)
}

/// W = 256, H = 144, S = 128, N = 64, shadow map 256 (so R = 256), table 512.
fn small() -> ParamSet {
    ParamSet::default()
        .with("screen.w", 256.0)
        .with("screen.h", 144.0)
        .with("slices", 128.0)
        .with("samples", 64.0)
        .with("shadow.size", 256.0)
}

fn bytes_of(plan: &Plan, name: &str) -> u64 {
    let resource = plan.resource(name);
    resource
        .unwrap_or_else(|| panic!("no resource `{name}`"))
        .bytes
}

#[test]
fn memory_report_matches_a_hand_computation() {
    let plan = load_and_compile(&graph("epipolar.ron"), &small()).expect("compiles");
    let (w, h, s, n, r) = (256u64, 144u64, 128u64, 64u64, 256u64);
    let extents = Extents {
        w,
        h,
        slices: s,
        samples: n,
        minmax: r,
        table: 512,
    };
    assert_eq!(Extents::of(&plan), extents);
    // The point-light table is an import, counted apart.
    let textures = without(texture_bytes(extents), &["point_light_table"]);
    let buffers = buffer_bytes(extents);
    for (name, bytes) in textures.iter().chain(&buffers) {
        assert_eq!(bytes_of(&plan, name), *bytes, "{name}");
    }
    let texture_sum = total(&textures);
    assert_eq!(plan.memory.requested_bytes, texture_sum + total(&buffers));
    // No two textures share a descriptor and a free interval, so each has its own slot; the
    // fix-up buffers reuse the march buffers' arena offsets.
    assert_eq!(plan.texture_slots.len(), textures.len());
    assert_eq!(plan.arena.size, 512 + w * h * 4);
    assert_eq!(plan.arena.size, aliased_arena_bytes(extents));
    assert_eq!(plan.memory.allocated_bytes, texture_sum + plan.arena.size);
    // Peak at the tree levels, the last pass where both trees live (the march reads tree b
    // alone): the export (whole frame), camera_z, end points, coordinates, epipolar z,
    // sources, slice UV, both trees and the march buffers; the ray march then swaps tree a
    // (r * s * 4) for the initial inscattering (n * s * 8, less).
    let at_tree_levels = w * h * 8
        + w * h * 4
        + s * 16
        + n * s * 8
        + n * s * 4
        + n * s * 4
        + s * 16
        + 2 * r * s * 4
        + 16
        + 4
        + n * s * 4;
    assert!(n * s * 8 < r * s * 4);
    assert_eq!(plan.memory.peak_live_bytes, at_tree_levels);
    // Camera depth (depth32float counted 4), shadow map, radiance and the table; the
    // light-colour texture is unused without stained glass.
    let imported = w * h * 4 + 256 * 256 * 4 + w * h * 8 + 512 * 512 * 16;
    assert_eq!(plan.memory.imported_bytes, imported);
}

#[test]
fn directional_scene_has_no_point_light_table_and_no_light_colour() {
    // The first light directional, and no further light a point light either.
    let params = small().with("point_light", 0.0).with("lights.point", 0.0);
    let plan = load_and_compile(&graph("frame.ron"), &params).expect("compiles");
    for name in ["point_light_table", "light_color"] {
        let r = plan.resources.iter().find(|r| r.name == name).expect(name);
        assert_eq!(r.placement, Placement::Unused, "{name}");
        assert_eq!(r.lifetime, None, "{name}");
    }
    let names: Vec<&str> = plan.passes.iter().map(|p| p.name.as_str()).collect();
    assert!(
        names.contains(&"scatter/ray_march_directional_trees"),
        "{names:?}"
    );
    let point = ["point_light_table", "ray_march_point", "fixup_point"];
    assert!(
        !names.iter().any(|n| point.iter().any(|p| n.contains(p))),
        "{names:?}"
    );
    // With stained glass the light-colour texture gets a slot.
    let glass = load_and_compile(&graph("frame.ron"), &small().with("colored_shafts", 1.0))
        .expect("compiles");
    let lc = glass
        .resources
        .iter()
        .find(|r| r.name == "light_color")
        .expect("light_color");
    assert!(matches!(lc.placement, Placement::TextureSlot(_)));
}

#[test]
fn trees_off_removes_their_passes_and_textures() {
    let plan = load_and_compile(&graph("epipolar.ron"), &small().with("use_trees", 0.0))
        .expect("compiles");
    // The plain march steps the slice's texels too, so only the trees go.
    for name in ["min_max_tree_a", "min_max_tree_b"] {
        let r = plan.resources.iter().find(|r| r.name == name).expect(name);
        assert_eq!(r.placement, Placement::Unused, "{name}");
    }
    let with = load_and_compile(&graph("epipolar.ron"), &small()).expect("compiles");
    assert_eq!(
        with.memory.requested_bytes - plan.memory.requested_bytes,
        2 * 256 * 128 * 4
    );
}

#[test]
fn frame_graph_composes_scatter_and_culls_the_unused_reference() {
    let plan = load_and_compile(&graph("frame.ron"), &small()).expect("compiles");
    let names: Vec<&str> = plan.passes.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names.first(), Some(&"shadow_map"));
    assert_eq!(names.last(), Some(&"tonemap"));
    assert!(names.contains(&"scatter/unwarp"));
    let culled: Vec<&str> = plan.culled.iter().map(|c| c.name.as_str()).collect();
    assert!(culled.contains(&"brute/brute_force_point"), "{culled:?}");
    // The child's resources are prefixed; its bindings keep the child's names.
    let unwarp = plan
        .passes
        .iter()
        .find(|p| p.name == "scatter/unwarp")
        .expect("unwarp");
    let scattered = unwarp
        .uses
        .iter()
        .find(|u| u.local_name == "scattered")
        .expect("scattered");
    assert_eq!(
        plan.resources[scattered.resource.0 as usize].name,
        "scattered_epipolar"
    );
    let z = unwarp
        .uses
        .iter()
        .find(|u| u.local_name == "camera_z")
        .expect("camera_z");
    assert_eq!(
        plan.resources[z.resource.0 as usize].name,
        "scatter/camera_z"
    );
    let bb = plan
        .resources
        .iter()
        .find(|r| r.name == "back_buffer")
        .expect("back buffer");
    assert_eq!(bb.role, Role::Import);
    // The reference variant swaps the subgraph without touching the scene passes.
    let brute =
        load_and_compile(&graph("frame.ron"), &small().with("brute_force", 1.0)).expect("compiles");
    let names: Vec<&str> = brute.passes.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "shadow_map",
            "camera",
            "point_light_table",
            "brute/brute_force_point",
            "tonemap_brute_force"
        ]
    );
}

#[test]
fn subgraph_passes_keep_the_stage_their_own_file_gives_them() {
    let desc = load(&graph("frame.ron")).expect("loads");
    // Counting the unshadowed scene passes, the two unshadowed scattering passes, the sun's
    // own interpolation and unwarp, the four rasterised scene passes (the masked casters'
    // shadow map apart), the two blended ones and the inscattering criterion's two refine
    // passes (67), the min/max
    // level builds' repeated passes unrolled for levels 2 ..= 13 (31 more than the 17 they
    // replaced), then the froxel grid's 11 (six injections, plain and jittered, each with
    // glass, without and without a shadow map, the reprojection and its history copy, two
    // integrations, apply), the march's 7 (full and half resolution, each with glass, without
    // and without a shadow map, and the upsample), their 2 tonemaps and the light colour's mip
    // chain for the froxel grid (levels 1 ..= 13).
    // Then the black radiance the further lights scatter against, and each of the 15
    // further lights' copies: light_scene.ron's 8 passes, light_scatter.ron's 4 sums and the
    // four methods' 102 passes, as the first light has them (131 less the frame's own 29).
    // Then the sky's: its five tables, the sky, its brute force, the two dome images, and
    // their two tonemaps; and the outdoor light shafts': the sun's eight cascade layers (solid
    // and masked casters each), the outdoor pass set's 26 (its 12 tree levels unrolled), its
    // brute force and their two tonemaps.
    assert_eq!(
        desc.passes.len(),
        67 + 31 + 11 + 7 + 2 + 13 + 1 + 15 * (8 + 4 + 102) + 5 + 4 + 2 + 16 + 26 + 1 + 2
    );
    assert!(desc.passes.iter().all(|p| p.stage.is_some()));
    // Subgraph passes, two levels deep included, keep the stage their own file gives them.
    let plan = load_and_compile(&graph("frame.ron"), &small()).expect("compiles");
    let stage = |name: &str| {
        let pass = plan.passes.iter().find(|p| p.name == name);
        pass.unwrap_or_else(|| panic!("no pass `{name}`"))
            .stage
            .as_deref()
    };
    assert_eq!(stage("shadow_map"), Some("scene"));
    assert_eq!(stage("scatter/reconstruct_z"), Some("coordinates"));
    let levels: Vec<Option<&str>> = plan
        .passes
        .iter()
        .filter(|p| p.name.starts_with("scatter/tree_levels/"))
        .map(|p| p.stage.as_deref())
        .collect();
    assert!(!levels.is_empty());
    assert!(
        levels.iter().all(|s| *s == Some("min/max trees")),
        "{levels:?}"
    );
    assert_eq!(stage("scatter/unwarp"), Some("unwarp + fix-up"));
    assert_eq!(stage("tonemap"), Some("tonemap"));
    let brute =
        load_and_compile(&graph("frame.ron"), &small().with("brute_force", 1.0)).expect("compiles");
    let stages: Vec<Option<&str>> = brute.passes.iter().map(|p| p.stage.as_deref()).collect();
    assert_eq!(
        stages,
        [
            Some("scene"),
            Some("scene"),
            Some("point-light table"),
            Some("brute force"),
            Some("tonemap")
        ]
    );
}

#[test]
fn every_profile_compiles_every_graph() {
    let profiles = graph("profiles.ron");
    for profile in [
        "high_quality",
        "balanced",
        "high_performance",
        "low",
        "gdc2013_high",
        "lavapipe",
    ] {
        let set = ParamSet::profile(&profiles, profile).expect("profile");
        for g in ["epipolar.ron", "brute_force.ron", "frame.ron"] {
            if let Err(e) = load_and_compile(&graph(g), &set) {
                panic!("{g} with {profile}:\n{e}");
            }
        }
    }
}

#[test]
fn gdc_profile_reproduces_the_per_sample_figures() {
    let set = ParamSet::profile(&graph("profiles.ron"), "gdc2013_high").expect("profile");
    let plan = load_and_compile(&graph("epipolar.ron"), &set).expect("compiles");
    let (s, n, r) = (1024u64, 1024u64, 4096u64);
    // Min/max pair at 4 bytes per node: 2 x 4 x R x S = 32 MiB, as in docs/technique.md.
    assert_eq!(
        bytes_of(&plan, "min_max_tree_a") + bytes_of(&plan, "min_max_tree_b"),
        2 * 4 * r * s
    );
    assert_eq!(2 * 4 * r * s, 32 << 20);
    // Epipolar samples here: coordinates 8 + z 4 + source 4 + two inscattering 8 + 8 bytes.
    let per_sample = [
        "coordinates",
        "epipolar_z",
        "interpolation_source",
        "initial_inscatter",
        "interpolated_inscatter",
    ]
    .iter()
    .map(|name| bytes_of(&plan, name))
    .sum::<u64>();
    assert_eq!(per_sample, 32 * n * s);
    // The slides' 88 MB: 36 bytes per epipolar sample (the ray-march list's 4 bytes stand in
    // for the stencil), the min/max pair, the 512^2 x 16-byte table and 4 bytes per pixel for
    // the fix-up list (the screen stencil): 36 + 32 + 4 + 15.625 MiB.
    let table = plan
        .resources
        .iter()
        .find(|r| r.name == "point_light_table")
        .expect("table");
    let counted = per_sample
        + bytes_of(&plan, "march_list")
        + 2 * 4 * r * s
        + table.bytes
        + bytes_of(&plan, "fixup_list");
    assert_eq!(
        counted,
        36 * n * s + 2 * 4 * r * s + 512 * 512 * 16 + 2560 * 1600 * 4
    );
    assert_eq!(counted as f64 / (1u64 << 20) as f64, 87.625);
}

#[test]
fn truncating_the_graph_at_every_byte_gives_an_error_never_a_panic() {
    let path = graph("epipolar.ron");
    let src = std::fs::read_to_string(&path).expect("read");
    let mut cut = 0usize;
    // Cutting only the trailing newline leaves a complete file.
    let complete = src.trim_end().len();
    for end in (0..complete).filter(|&i| src.is_char_boundary(i)) {
        let result = load_str(&path, &src[..end]);
        assert!(result.is_err(), "truncated at byte {end} still loads");
        cut += 1;
    }
    assert!(cut > 1000);
    assert!(load(&path).is_ok());
}

#[test]
fn unknown_profile_lists_the_known_ones_at_the_profiles_field() {
    let path = graph("profiles.ron");
    let e = ParamSet::profile(&path, "ultra").expect_err("unknown");
    let src = std::fs::read_to_string(&path).expect("read");
    let line = src
        .lines()
        .position(|l| l.contains("profiles: {"))
        .expect("field") as u32
        + 1;
    let column = src
        .lines()
        .nth(line as usize - 1)
        .and_then(|l| l.find('{'))
        .expect("brace") as u32
        + 1;
    assert_eq!(
        (e.list()[0].location.line, e.list()[0].location.column),
        (line, column)
    );
    assert_eq!(
        e.list()[0].message,
        "no profile `ultra` (expected one of: balanced, froxel_16x64, froxel_32x32, froxel_8x128, gdc2013_high, high_performance, high_quality, lavapipe, low, march_16, march_256, march_64, outdoor_balanced, outdoor_hd_balanced, outdoor_hd_high_performance, outdoor_hd_high_quality, outdoor_high_performance, outdoor_high_quality)"
    );
    // A profile value for a parameter the graph lacks is skipped; an override is not.
    let set = ParamSet::profile(&path, "balanced").expect("profile");
    assert!(load_and_compile(&graph("brute_force.ron"), &set).is_ok());
    let strict = set.with("slices", 64.0);
    let e = load_and_compile(&graph("brute_force.ron"), &strict).expect_err("unknown");
    assert!(
        e.list()[0]
            .message
            .starts_with("unknown parameter `slices`"),
        "{e}"
    );
}

/// Requested and allocated bytes of `epipolar.ron` from the shared table.
fn formula(w: u64, h: u64, slices: u64, samples: u64, minmax: u64) -> (u64, u64) {
    let extents = Extents {
        w,
        h,
        slices,
        samples,
        minmax,
        table: 512,
    };
    // The point-light table is an import.
    let textures = total(&without(texture_bytes(extents), &["point_light_table"]));
    let buffers = total(&buffer_bytes(extents));
    (textures + buffers, textures + aliased_arena_bytes(extents))
}

#[test]
fn every_profile_meets_its_formula() {
    let profiles = graph("profiles.ron");
    let cases = [
        ("high_quality", (1280, 720, 1024, 1024, 4096)),
        ("balanced", (1280, 720, 1024, 512, 2048)),
        ("high_performance", (1280, 720, 512, 512, 1024)),
        ("low", (1280, 720, 128, 128, 1024)),
        ("gdc2013_high", (2560, 1600, 1024, 1024, 4096)),
        ("lavapipe", (256, 144, 128, 128, 256)),
    ];
    for (profile, (w, h, s, n, r)) in cases {
        let set = ParamSet::profile(&profiles, profile).expect("profile");
        let plan = load_and_compile(&graph("epipolar.ron"), &set).expect("compiles");
        let (requested, allocated) = formula(w, h, s, n, r);
        assert_eq!(plan.memory.requested_bytes, requested, "{profile}");
        assert_eq!(plan.memory.allocated_bytes, allocated, "{profile}");
    }
}
