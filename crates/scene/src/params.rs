//! The graph parameters a scene implies (`point_light`, `colored_shafts`, `shadow.size`, ...).

use crate::light::LightKind;
use crate::scene::Scene;
use std::collections::BTreeMap;

/// Parameter name -> value, to override a graph's defaults with. 1 means true, 0 false.
///
/// - `point_light`: 1 for point and spot lights (table look-ups), 0 for directional;
/// - `spot_light`, `directional_light`: 1 for that kind;
/// - `colored_shafts`: 1 with stained glass (a light-colour texture is rendered);
/// - `shadow_casters`: 1 when something can shadow the light (primitives, glass or a mesh that
///   casts shadows, and the light's `casts_shadows`); 0 lets the frame skip the shadow map and
///   the march;
/// - `shadow.size`: shadow-map width and height in texels;
/// - `max_distance`: maximum tracing distance (the camera's far plane);
/// - `table_range`: the point-light table's range D.
pub fn graph_params(scene: &Scene) -> BTreeMap<String, f64> {
    let flag = |b: bool| if b { 1.0 } else { 0.0 };
    let kind = scene.light.kind;
    [
        (
            "point_light",
            flag(!matches!(kind, LightKind::Directional { .. })),
        ),
        ("spot_light", flag(matches!(kind, LightKind::Spot { .. }))),
        (
            "directional_light",
            flag(matches!(kind, LightKind::Directional { .. })),
        ),
        ("colored_shafts", flag(scene.glass.is_some())),
        ("shadow_casters", flag(has_shadow_casters(scene))),
        ("shadow.size", f64::from(scene.shadow_size)),
        ("max_distance", scene.max_distance()),
        ("table_range", scene.table_range()),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_owned(), v))
    .collect()
}

/// Whether anything shadows the light: with nothing, every point it reaches is lit, so the
/// inscattering along a ray is the unshadowed integral.
pub fn has_shadow_casters(scene: &Scene) -> bool {
    let casting_mesh = scene.meshes.instances.iter().any(|i| i.casts_shadows);
    scene.light.casts_shadows
        && (!scene.primitives.is_empty() || scene.glass.is_some() || casting_mesh)
}
