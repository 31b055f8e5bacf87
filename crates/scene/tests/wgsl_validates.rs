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
        vec![("shadow_fs".to_owned(), naga::ShaderStage::Fragment)]
    );
}

#[test]
fn light_colour_pass() {
    assert_eq!(
        entry_points("scene/light_color.wgsl"),
        vec![("light_color_fs".to_owned(), naga::ShaderStage::Fragment)]
    );
}

#[test]
fn shade_pass() {
    let names: Vec<String> = entry_points("scene/shade.wgsl")
        .into_iter()
        .map(|e| e.0)
        .collect();
    assert_eq!(names, vec!["shade_fs", "shade_colored_fs"]);
}
