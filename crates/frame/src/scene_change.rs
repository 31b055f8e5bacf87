//! What a change of scene asks of a running frame: another plan (the parameters it implies
//! differ), new scene bindings, or new camera and light blocks alone.

use crate::error::FrameError;
use crate::scene_inputs::NOT_GRAPH_PARAMS;
use epigraph_scene::light::Light;
use epigraph_scene::params::graph_params;
use epigraph_scene::uniforms::primitives_gpu;
use epigraph_scene::Scene;

/// The plan parameter `then` implies differently from `now` (the lights rendered and their
/// kinds, the glass, the tracing distance and, with `primitives`, the primitive count), as
/// the error that says so.
pub(crate) fn needs_plan(now: &Scene, then: &Scene, primitives: bool) -> Option<FrameError> {
    let implied = |s: &Scene| {
        let mut p = graph_params(s);
        // The table's range reaches the shaders through the light block, not the plan.
        p.retain(|name, _| !NOT_GRAPH_PARAMS.contains(&name.as_str()));
        // A view move keeps the primitives: their count is compared for a new scene only.
        if primitives {
            p.insert("primitives".to_owned(), primitives_gpu(s).len() as f64);
        }
        p
    };
    let (now, then) = (implied(now), implied(then));
    let (name, &to) = then.iter().find(|(k, v)| now.get(*k) != Some(*v))?;
    Some(FrameError::SceneNeedsPlan {
        name: name.clone(),
        from: now.get(name).copied().unwrap_or(f64::NAN),
        to,
    })
}

/// Whether `a` and `b` differ in their camera and lights alone, what
/// [`crate::FrameDriver::set_view`] moves.
pub(crate) fn same_but_the_view(a: &Scene, b: &Scene) -> bool {
    // The time of day moves the sun, which is the view's light.
    let air = |s: &Scene| {
        s.atmosphere
            .map(|x| (x.planet, x.sun_path, x.origin_height))
    };
    a.medium == b.medium
        && air(a) == air(b)
        && a.ambient == b.ambient
        && a.primitives == b.primitives
        && a.glass == b.glass
        && a.meshes == b.meshes
}

/// Whether two lights light the scene alike: the shadow range is fitted to the view, so it
/// changes with the camera alone.
pub(crate) fn same_light(a: &Light, b: &Light) -> bool {
    a.kind == b.kind && a.radiance == b.radiance && a.casts_shadows == b.casts_shadows
}
