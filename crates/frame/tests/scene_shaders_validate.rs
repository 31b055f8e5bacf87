//! Every scene shader composes, parses and validates with naga, with its entry points.

use std::path::PathBuf;

fn entry_points(path: &str) -> Vec<(String, naga::ShaderStage)> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shaders");
    let shader = epigraph_resources::shader::load_shader(&root, path.as_ref())
        .unwrap_or_else(|e| panic!("{e}"));
    shader
        .module
        .entry_points
        .iter()
        .map(|e| (e.name.clone(), e.stage))
        .collect()
}

#[test]
fn shadow_map_pass() {
    assert_eq!(
        entry_points("scene/shadow_map.wgsl"),
        vec![("shadow_map_main".to_owned(), naga::ShaderStage::Fragment)]
    );
}

#[test]
fn light_colour_pass() {
    assert_eq!(
        entry_points("scene/light_color.wgsl"),
        vec![("light_color_main".to_owned(), naga::ShaderStage::Fragment)]
    );
}

#[test]
fn camera_pass() {
    assert_eq!(
        entry_points("scene/camera.wgsl"),
        vec![("camera_main".to_owned(), naga::ShaderStage::Fragment)]
    );
}

#[test]
fn point_light_table_pass() {
    assert_eq!(
        entry_points("point_light_table.wgsl"),
        vec![(
            "point_light_table_main".to_owned(),
            naga::ShaderStage::Compute
        )]
    );
}

/// The brute force's one file in its four permutations: one entry each, the table bound only
/// for point and spot lights and the light colour only through glass.
#[test]
fn brute_force_permutations() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shaders");
    for point in [0.0, 1.0] {
        for colored in [0.0, 1.0] {
            let defines = [
                ("COLORED".to_owned(), colored),
                ("POINT_LIGHT".to_owned(), point),
            ];
            let shader = epigraph_resources::shader::load_shader_defined(
                &root,
                "brute_force/pixel_march.wgsl".as_ref(),
                &defines,
            )
            .unwrap_or_else(|e| panic!("{defines:?}: {e}"));
            let entries: Vec<_> = shader
                .module
                .entry_points
                .iter()
                .map(|e| (e.name.as_str(), e.stage))
                .collect();
            assert_eq!(
                entries,
                [("brute_force_main", naga::ShaderStage::Compute)],
                "{defines:?}"
            );
            let used = |name: &str| {
                shader
                    .entry_uses("brute_force_main", name)
                    .unwrap_or_else(|| panic!("no global {name}"))
            };
            assert_eq!(used("point_light_table"), point == 1.0, "{defines:?}");
            assert_eq!(used("light_color"), colored == 1.0, "{defines:?}");
        }
    }
}

#[test]
fn rasterised_scene_passes() {
    let mut entries = entry_points("scene/raster.wgsl");
    entries.sort_by(|a, b| a.0.cmp(&b.0));
    let (v, f) = (naga::ShaderStage::Vertex, naga::ShaderStage::Fragment);
    let expected: Vec<(String, naga::ShaderStage)> = [
        ("camera_blend_fs", f),
        ("camera_fs", f),
        ("camera_light_fs", f),
        ("camera_light_unshadowed_fs", f),
        ("camera_main", f),
        ("camera_unshadowed_blend_fs", f),
        ("camera_unshadowed_fs", f),
        ("camera_unshadowed_main", f),
        ("camera_vs", v),
        ("cascade_shadow_vs", v),
        ("shadow_fs", f),
        ("shadow_map_cleared_main", f),
        ("shadow_solid_fs", f),
        ("shadow_vs", v),
    ]
    .iter()
    .map(|(n, s)| (n.to_string(), *s))
    .collect();
    assert_eq!(entries, expected);
}

/// A further light's ray-cast surface pass and the sums of several lights: each its own
/// vertex stage (Render passes, blended) and the fragment entries frame.ron names.
#[test]
fn further_light_passes() {
    let (v, f) = (naga::ShaderStage::Vertex, naga::ShaderStage::Fragment);
    let named = |list: &[(&str, naga::ShaderStage)]| -> Vec<(String, naga::ShaderStage)> {
        list.iter().map(|(n, s)| (n.to_string(), *s)).collect()
    };
    let mut light = entry_points("scene/camera_light.wgsl");
    light.sort_by(|a, b| a.0.cmp(&b.0));
    assert_eq!(
        light,
        named(&[
            ("camera_light_main", f),
            ("camera_light_unshadowed_main", f),
            ("camera_main", f),
            ("camera_unshadowed_main", f),
            ("light_pass_vs", v),
            ("shadow_map_cleared_main", f),
        ])
    );
    let mut sums = entry_points("accumulate.wgsl");
    sums.sort_by(|a, b| a.0.cmp(&b.0));
    assert_eq!(
        sums,
        named(&[
            ("accumulate_main", f),
            ("black_main", f),
            ("light_pass_vs", v)
        ])
    );
}
