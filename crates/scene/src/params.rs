//! The graph parameters a scene implies (`point_light`, `colored_shafts`, `shadow.size`,
//! `lights`, ...).

use crate::light::{Light, LightKind};
use crate::scene::Scene;
use std::collections::BTreeMap;

// The lights the parameters are over, beside them for hosts that bind one block per light.
pub use crate::reach::rendered_lights;

/// Parameter name -> value, to override a graph's defaults with. 1 means true, 0 false.
///
/// The frame renders the lights of [`rendered_lights`] (those that reach the view), in that
/// order: instance k of the frame graph is the k-th rendered light, and instance 0, the first
/// rendered light, is the one the single-light keys describe. That is [`Scene::light`] unless
/// it cannot light the view.
///
/// - `point_light`: 1 for a point or spot first rendered light (table look-ups), 0 for a
///   directional one;
/// - `spot_light`, `directional_light`: 1 when the first rendered light is of that kind;
/// - `colored_shafts`: 1 with stained glass (a light-colour texture is rendered) when the
///   first rendered light is [`Scene::light`], the light the glass tints;
/// - `shadow_casters`: 1 when something can shadow the first rendered light (primitives,
///   glass or a mesh that casts shadows, and the light's `casts_shadows`); 0 lets the frame
///   skip its shadow map and the march;
/// - `shadow.size`: every shadow map's width and height in texels;
/// - `max_distance`: maximum tracing distance (the camera's far plane);
/// - `table_range`: the point-light table's range D (covering every light);
/// - `lights`: how many lights the frame renders (at least 1);
/// - `lights.point`, `lights.spot`, `lights.shadowed`: bit masks over the rendered lights,
///   bit k (2^k) set when the k-th rendered light is point or spot (uses the point-light
///   table), is a spot, or has something to shadow it ([`light_has_shadow_casters`]).
pub fn graph_params(scene: &Scene) -> BTreeMap<String, f64> {
    let flag = |b: bool| if b { 1.0 } else { 0.0 };
    let rendered = rendered_lights(scene);
    let first = scene.light_at(rendered[0]);
    let positional = |l: &Light| !matches!(l.kind, LightKind::Directional { .. });
    let spot = |l: &Light| matches!(l.kind, LightKind::Spot { .. });
    let mask = |test: &dyn Fn(&Light) -> bool| {
        rendered
            .iter()
            .enumerate()
            .filter(|&(_, &i)| test(scene.light_at(i)))
            .map(|(k, _)| 2f64.powi(k as i32))
            .sum::<f64>()
    };
    let shadowed = |l: &Light| light_has_shadow_casters(scene, l);
    [
        ("point_light", flag(positional(first))),
        ("spot_light", flag(spot(first))),
        ("directional_light", flag(!positional(first))),
        (
            "colored_shafts",
            flag(scene.glass.is_some() && rendered[0] == 0),
        ),
        ("shadow_casters", flag(shadowed(first))),
        ("shadow.size", f64::from(scene.shadow_size)),
        ("max_distance", scene.max_distance()),
        ("table_range", scene.table_range()),
        ("lights", rendered.len() as f64),
        ("lights.point", mask(&positional)),
        ("lights.spot", mask(&spot)),
        ("lights.shadowed", mask(&shadowed)),
        ("atmosphere", flag(scene.atmosphere.is_some())),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_owned(), v))
    .collect()
}

/// Whether anything shadows the first light ([`light_has_shadow_casters`] of
/// [`Scene::light`]).
pub fn has_shadow_casters(scene: &Scene) -> bool {
    light_has_shadow_casters(scene, &scene.light)
}

/// Whether anything shadows `light`: with nothing, every point it reaches is lit, so the
/// inscattering along a ray is the unshadowed integral.
pub fn light_has_shadow_casters(scene: &Scene, light: &Light) -> bool {
    let casting_mesh = scene.meshes.instances.iter().any(|i| i.casts_shadows);
    light.casts_shadows && (!scene.primitives.is_empty() || scene.glass.is_some() || casting_mesh)
}
