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

#[test]
fn brute_force_variants() {
    for (file, entry) in [
        ("brute_force/point.wgsl", "brute_force_point_main"),
        (
            "brute_force/point_colored.wgsl",
            "brute_force_point_colored_main",
        ),
        (
            "brute_force/directional.wgsl",
            "brute_force_directional_main",
        ),
        (
            "brute_force/directional_colored.wgsl",
            "brute_force_directional_colored_main",
        ),
    ] {
        assert_eq!(
            entry_points(file),
            vec![(entry.to_owned(), naga::ShaderStage::Compute)],
            "{file}"
        );
    }
}

#[test]
fn rasterised_scene_passes() {
    let mut entries = entry_points("scene/raster.wgsl");
    entries.sort_by(|a, b| a.0.cmp(&b.0));
    let (v, f) = (naga::ShaderStage::Vertex, naga::ShaderStage::Fragment);
    let expected: Vec<(String, naga::ShaderStage)> = [
        ("camera_fs", f),
        ("camera_main", f),
        ("camera_unshadowed_fs", f),
        ("camera_unshadowed_main", f),
        ("camera_vs", v),
        ("shadow_fs", f),
        ("shadow_map_cleared_main", f),
        ("shadow_vs", v),
    ]
    .iter()
    .map(|(n, s)| (n.to_string(), *s))
    .collect();
    assert_eq!(entries, expected);
}
