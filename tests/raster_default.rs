//! Which scene passes a frame plans by default: the shipped colonnade (9 primitives) and a
//! scene of 16 are ray-cast, as the accuracy figures are; 17 primitives and more are drawn by
//! the rasterised passes, where ray casting would cost pixels x primitives; `--set raster=0`
//! still ray-casts any analytic scene and `raster=1` rasterises the colonnade. Pure
//! compilation, no GPU.

mod plan_support;

use epigraph_frame::{FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_scene::Scene;
use plan_support::{root, scene};

/// The colonnade with `n` primitives: its own, then small spheres along the floor.
fn with_primitives(n: usize) -> Scene {
    let text = std::fs::read_to_string(root().join("graphs/scenes/spot_colonnade.ron")).unwrap();
    let own = text.matches("Cylinder(").count() + text.matches("Box(").count() + 1;
    let spheres: String = (own..n)
        .map(|i| {
            let x = -8.0 + i as f64 * 0.1;
            format!("Sphere(center: ({x}, 0.2, 4.0), radius: 0.1, albedo: (0.5, 0.5, 0.5)),\n")
        })
        .collect();
    let text = text.replacen("primitives: [", &format!("primitives: [\n{spheres}"), 1);
    let scene = epigraph_scene::parse(&root().join("many.ron"), &text).unwrap();
    assert_eq!(scene.primitives.len(), n);
    scene
}

/// The names of the planned scene passes (shadow map and camera).
fn scene_passes(scene: &Scene, raster: Option<f64>) -> Vec<String> {
    let mut spec = FrameSpec::new(&root(), Variant::by_name("epipolar").unwrap());
    if let Some(v) = raster {
        spec.params = ParamSet::default().with("raster", v);
    }
    let plan = spec.compile(scene).unwrap_or_else(|e| panic!("{e}"));
    let mut names: Vec<String> = plan
        .passes
        .iter()
        .filter(|p| p.name.starts_with("shadow_map") || p.name.starts_with("camera"))
        .map(|p| p.name.clone())
        .collect();
    names.sort();
    names
}

#[test]
fn scenes_over_sixteen_primitives_are_rasterised_by_default() {
    let ray_cast = ["camera", "shadow_map"];
    let raster = [
        "camera_raster",
        "shadow_map_masked_raster",
        "shadow_map_raster",
    ];
    assert_eq!(scene_passes(&scene("spot_colonnade"), None), ray_cast);
    assert_eq!(scene_passes(&with_primitives(16), None), ray_cast);
    assert_eq!(scene_passes(&with_primitives(17), None), raster);
    assert_eq!(scene_passes(&with_primitives(2000), None), raster);
    assert_eq!(scene_passes(&with_primitives(2000), Some(0.0)), ray_cast);
    assert_eq!(scene_passes(&scene("spot_colonnade"), Some(1.0)), raster);
}
