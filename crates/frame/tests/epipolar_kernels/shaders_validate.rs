//! Every kernel of `shaders/epipolar/` composes, parses and validates with naga, and the
//! uniform block's WGSL layout matches its Rust mirror.

use epigraph_passes_scatter::epipolar::uniforms::EpipolarParams;
use epigraph_resources::shader::{load_shader, load_shader_defined, Shader};
use std::path::{Path, PathBuf};

fn shader_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shaders")
}

fn load(file: &str) -> Shader {
    let path = Path::new("epipolar").join(file);
    load_shader(&shader_root(), &path).unwrap_or_else(|e| panic!("{e}"))
}

fn entry_points(shader: &Shader) -> Vec<&str> {
    shader
        .module
        .entry_points
        .iter()
        .map(|e| e.name.as_str())
        .collect()
}

#[test]
fn every_epipolar_shader_validates_and_has_its_entry_points() {
    let want: &[(&str, &[&str])] = &[
        ("common.wgsl", &[]),
        ("cone_interval.wgsl", &[]),
        ("slice_end_points.wgsl", &["slice_end_points_main"]),
        ("coordinates.wgsl", &["coordinates_main"]),
        (
            "mark_ray_march.wgsl",
            &["clear_march_args_main", "mark_ray_march_main"],
        ),
        ("slice_uv.wgsl", &["slice_uv_main"]),
        ("min_max_init.wgsl", &["min_max_init_main"]),
        ("min_max_levels.wgsl", &["min_max_levels_main"]),
        (
            "min_max_level_fragment.wgsl",
            &["min_max_level_from_a_fs", "min_max_level_from_b_fs"],
        ),
        ("min_max_level_compute.wgsl", &["min_max_level_main"]),
        (
            "interpolate.wgsl",
            &["interpolate_main", "interpolate_directional_main"],
        ),
        (
            "unwarp.wgsl",
            &[
                "clear_fixup_args_main",
                "unwarp_main",
                "unwarp_directional_main",
            ],
        ),
        ("slice_uv_cascades.wgsl", &["slice_uv_cascades_main"]),
        (
            "min_max_init_cascades.wgsl",
            &["min_max_init_cascades_main"],
        ),
        ("interpolate_outdoor.wgsl", &["interpolate_outdoor_main"]),
        ("unwarp_outdoor.wgsl", &["unwarp_outdoor_main"]),
        ("outdoor_brute_force.wgsl", &["outdoor_brute_force_main"]),
        ("reconstruct_z.wgsl", &["reconstruct_z_main"]),
        ("unshadowed_point.wgsl", &["unshadowed_point_main"]),
        (
            "unshadowed_directional.wgsl",
            &["unshadowed_directional_main"],
        ),
    ];
    for (file, entries) in want {
        assert_eq!(entry_points(&load(file)), *entries, "{file}");
    }
    // No file in the folder escapes the list above; the fragments are validated inside the
    // kernels that include them.
    let fragments = [
        "min_max_node.wgsl",
        "march_core.wgsl",
        "light_point.wgsl",
        "light_directional.wgsl",
        "unshadowed_core.wgsl",
        "unshadowed.wgsl",
        "f16_bounds.wgsl",
        "slice_plane.wgsl",
        "slice_span.wgsl",
        "unwarp_filter.wgsl",
        "interpolation_sources.wgsl",
        "outdoor_ray.wgsl",
        "outdoor_knots.wgsl",
        "outdoor_cascades.wgsl",
        "outdoor_composite.wgsl",
    ];
    let mut on_disk: Vec<String> = std::fs::read_dir(shader_root().join("epipolar"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    on_disk.sort();
    let mut listed: Vec<String> = want.iter().map(|(f, _)| f.to_string()).collect();
    // The files that need their pass's defines (validated in their permutations below).
    listed.extend(["ray_march.wgsl", "refine.wgsl", "outdoor_march.wgsl"].map(str::to_owned));
    listed.extend(fragments.iter().map(|f| f.to_string()));
    listed.sort();
    assert_eq!(on_disk, listed);
}

#[test]
fn epipolar_params_layout_matches_wgsl() {
    let shader = load("common.wgsl");
    let module = &shader.module;
    let (_, ty) = module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref() == Some("EpipolarParams"))
        .expect("EpipolarParams in common.wgsl");
    let naga::TypeInner::Struct { members, span } = &ty.inner else {
        panic!("EpipolarParams is not a struct");
    };
    assert_eq!(*span as usize, std::mem::size_of::<EpipolarParams>());
    let offsets: Vec<(String, u32)> = members
        .iter()
        .map(|m| (m.name.clone().unwrap_or_default(), m.offset))
        .collect();
    let rust = vec![
        (
            "counts".to_owned(),
            std::mem::offset_of!(EpipolarParams, counts) as u32,
        ),
        (
            "tree".to_owned(),
            std::mem::offset_of!(EpipolarParams, tree) as u32,
        ),
        (
            "thresholds".to_owned(),
            std::mem::offset_of!(EpipolarParams, thresholds) as u32,
        ),
        (
            "ranges".to_owned(),
            std::mem::offset_of!(EpipolarParams, ranges) as u32,
        ),
    ];
    assert_eq!(offsets, rust);
}

/// Whether entry point `entry` of `shader` reads or writes the global called `name`.
fn uses_global(shader: &Shader, entry: &str, name: &str) -> bool {
    shader
        .entry_uses(entry, name)
        .unwrap_or_else(|| panic!("no entry {entry} or global {name}"))
}

/// The one ray-march file in its four permutations: each validates with every entry point, and
/// each entry binds the table only for point and spot lights and the light colour only through
/// glass.
#[test]
fn ray_march_permutations_validate_and_bind_only_what_they_read() {
    let entries = [
        "ray_march_main",
        "ray_march_trees_main",
        "ray_march_trees_masked_main",
        "fixup_main",
    ];
    for point in [0.0, 1.0] {
        for colored in [0.0, 1.0] {
            let defines = [
                ("COLORED".to_owned(), colored),
                ("POINT_LIGHT".to_owned(), point),
            ];
            let path = Path::new("epipolar/ray_march.wgsl");
            let shader = load_shader_defined(&shader_root(), path, &defines)
                .unwrap_or_else(|e| panic!("{defines:?}: {e}"));
            assert_eq!(entry_points(&shader), entries, "{defines:?}");
            for entry in ["ray_march_main", "ray_march_trees_main", "fixup_main"] {
                let at = format!("{entry} {defines:?}");
                assert_eq!(
                    uses_global(&shader, entry, "point_light_table"),
                    point == 1.0,
                    "{at}"
                );
                assert_eq!(
                    uses_global(&shader, entry, "light_color"),
                    colored == 1.0,
                    "{at}"
                );
            }
        }
    }
    // Without its defines the file names what is missing, where.
    let error = load_shader(&shader_root(), Path::new("epipolar/ray_march.wgsl"))
        .unwrap_err()
        .to_string();
    assert!(
        error.starts_with(
            "epipolar/ray_march.wgsl:7:1: `#if POINT_LIGHT`: the pass defines nothing"
        ),
        "{error}"
    );
}

/// The refine file per criterion: depth binds neither the medium nor the table, inscattering
/// binds the medium, and the table only for point and spot lights; the outdoor one binds the
/// atmosphere and no medium.
#[test]
fn refine_permutations_validate_and_bind_only_what_they_read() {
    for (inscatter, point, outdoor) in [
        (0.0, 0.0, 0.0),
        (1.0, 1.0, 0.0),
        (1.0, 0.0, 0.0),
        (0.0, 0.0, 1.0),
    ] {
        let defines = [
            ("INSCATTER_CRITERION".to_owned(), inscatter),
            ("POINT_LIGHT".to_owned(), point),
            ("OUTDOOR".to_owned(), outdoor),
        ];
        let path = Path::new("epipolar/refine.wgsl");
        let shader = load_shader_defined(&shader_root(), path, &defines)
            .unwrap_or_else(|e| panic!("{defines:?}: {e}"));
        assert_eq!(entry_points(&shader), ["refine_main"], "{defines:?}");
        let reads = |name| {
            shader
                .module
                .global_variables
                .iter()
                .any(|(_, g)| g.name.as_deref() == Some(name))
                && uses_global(&shader, "refine_main", name)
        };
        assert_eq!(reads("medium"), inscatter == 1.0, "{defines:?}");
        assert_eq!(reads("point_light_table"), point == 1.0, "{defines:?}");
        assert_eq!(reads("atmosphere"), outdoor == 1.0, "{defines:?}");
        assert!(reads("epipolar_z"), "{defines:?}");
    }
}

/// The outdoor march's walks: the fix-up's own line binds neither the slices' lines nor the
/// trees, the slice walk the lines alone, the tree walk both.
#[test]
fn outdoor_march_walks_bind_only_what_they_read() {
    for (walk, trees) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)] {
        let defines = [("WALK".to_owned(), walk), ("TREES".to_owned(), trees)];
        let path = Path::new("epipolar/outdoor_march.wgsl");
        let shader = load_shader_defined(&shader_root(), path, &defines)
            .unwrap_or_else(|e| panic!("{defines:?}: {e}"));
        assert_eq!(
            entry_points(&shader),
            ["ray_march_outdoor_main", "fixup_outdoor_main"]
        );
        let declared = |name| {
            shader
                .module
                .global_variables
                .iter()
                .any(|(_, g)| g.name.as_deref() == Some(name))
        };
        let entry = if walk == 1.0 {
            "ray_march_outdoor_main"
        } else {
            "fixup_outdoor_main"
        };
        let reads = |name| declared(name) && uses_global(&shader, entry, name);
        assert_eq!(reads("slice_uv_cascades"), walk == 1.0, "{defines:?}");
        assert_eq!(reads("min_max_tree_b"), trees == 1.0, "{defines:?}");
        assert!(reads("cascade_shadow"), "{defines:?}");
    }
}
