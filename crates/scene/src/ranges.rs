//! Depth ranges derived from the whole scene: how far the camera traces, whether its depth
//! projection resolves that, and where a perspective light's shadow projection starts.

use crate::camera::Camera;
use crate::checker::{num, rounded, Checker};
use crate::glass::Glass;
use crate::light::LightKind;
use crate::limits::{MAX_DEPTH_RATIO, REACH_OPTICAL_DEPTH, SHADOW_DEPTH_RATIO};
use crate::medium::Medium;
use crate::primitive::Primitive;
use crate::scene::Scene;
use glam::DVec3;

/// Distance beyond which the medium passes less than e^-[`REACH_OPTICAL_DEPTH`] of the light
/// in its clearest channel (infinite without extinction).
pub fn medium_reach(medium: &Medium) -> f64 {
    let beta = medium.extinction().min_element();
    if beta > 0.0 {
        REACH_OPTICAL_DEPTH / beta
    } else {
        f64::INFINITY
    }
}

/// The camera's tracing distance: the file's far plane, clamped to the medium's reach (what
/// lies beyond adds less than the radiance targets resolve), never below the farthest
/// light's distance (the medium round a light is the brightest a ray passes), or 2 near.
pub fn tracing_distance(camera: &Camera, medium: &Medium, lights: &[LightKind]) -> f64 {
    let light_distance = lights
        .iter()
        .filter_map(LightKind::position)
        .map(|p| (p - camera.position).length())
        .fold(0.0, f64::max);
    let needed = medium_reach(medium)
        .max(light_distance)
        .max(2.0 * camera.near);
    camera.far.min(needed)
}

/// Reports a camera whose far / near ratio f32 depth cannot resolve; `file_far` is the far
/// plane as written, `camera.far` the tracing distance.
pub(crate) fn check_camera_depth(c: &mut Checker, camera: &Camera, file_far: f64) {
    let (near, far) = (camera.near, camera.far);
    if far <= near * MAX_DEPTH_RATIO {
        return;
    }
    let far_text = if far < file_far {
        format!(
            "the traced distance {} (the far plane {} clamped to the medium's reach)",
            num(far),
            num(file_far)
        )
    } else {
        format!("far {}", num(far))
    };
    c.fail_at(
        &["camera", "near"],
        format!(
            "{} is too small for {far_text}: f32 depth holds a far / near ratio of at most {}, so near must be at least {} m (or far at most {} m)",
            num(near),
            num(MAX_DEPTH_RATIO),
            rounded(far / MAX_DEPTH_RATIO, true),
            rounded(near * MAX_DEPTH_RATIO, false),
        ),
    );
}

/// The nearest surface to `p`: its distance and what it is (`primitives[3]`, `glass`).
pub fn nearest_surface(
    primitives: &[Primitive],
    glass: Option<&Glass>,
    p: DVec3,
) -> Option<(f64, String)> {
    let shapes = primitives
        .iter()
        .enumerate()
        .map(|(i, prim)| (prim.shape.distance(p), format!("primitives[{i}]")));
    let pane = glass.map(|g| (g.distance(p), "glass".to_owned()));
    shapes.chain(pane).min_by(|a, b| a.0.total_cmp(&b.0))
}

/// Cosine of the angle between a perspective light's axis and its shadow frustum's corners
/// (the square frustum's half-angle times sqrt 2 in tangent).
fn corner_cos(kind: &LightKind) -> f64 {
    let half = match *kind {
        LightKind::Point { shadow_fov, .. } => 0.5 * shadow_fov,
        LightKind::Spot {
            cone_half_angle, ..
        } => cone_half_angle,
        LightKind::Directional { .. } => 0.0,
    };
    let tan = half.tan();
    1.0 / (1.0 + 2.0 * tan * tan).sqrt()
}

/// Near and far planes of a perspective light's shadow projection ((0, 2 x extent) for a
/// directional light's box), given the distance from the light to the nearest surface.
///
/// Far reaches the farthest point the camera traces. Near is far / [`SHADOW_DEPTH_RATIO`],
/// or nearer when a surface is: at most the depth along the axis that a surface inside the
/// frustum can have, so that every occluder lands in the map.
pub fn shadow_planes(kind: &LightKind, camera: &Camera, nearest: Option<f64>) -> (f64, f64) {
    let position = match *kind {
        LightKind::Directional { shadow_extent, .. } => return (0.0, 2.0 * shadow_extent),
        LightKind::Point { position, .. } | LightKind::Spot { position, .. } => position,
    };
    let far = (position - camera.position).length() + camera.far;
    let near = nearest.map_or(f64::INFINITY, |d| d * corner_cos(kind));
    (near.min(far / SHADOW_DEPTH_RATIO), far)
}

/// [`shadow_planes`], or `None` with an error at the light's `position` (`c` stands at the
/// light) when the near plane a surface needs makes a far / near ratio f32 depth does not
/// resolve.
pub(crate) fn shadow_depth_range(
    c: &mut Checker,
    kind: &LightKind,
    camera: &Camera,
    nearest: Option<(f64, String)>,
) -> Option<(f64, f64)> {
    let range = resolvable_shadow_planes(kind, camera, nearest);
    if let Err(message) = &range {
        c.fail_at(&["position"], message.clone());
    }
    range.ok()
}

/// [`shadow_planes`], or why f32 depth cannot resolve the far / near ratio the nearest
/// surface needs.
fn resolvable_shadow_planes(
    kind: &LightKind,
    camera: &Camera,
    nearest: Option<(f64, String)>,
) -> Result<(f64, f64), String> {
    let (near, far) = shadow_planes(kind, camera, nearest.as_ref().map(|n| n.0));
    // An orthographic box's depth is linear: no ratio to keep.
    if near >= far / MAX_DEPTH_RATIO || kind.position().is_none() {
        return Ok((near, far));
    }
    let (distance, what) = nearest.unwrap_or_default();
    let cos = corner_cos(kind);
    Err(format!(
        "the light is {} m from {what}: its shadow map reaches {} m and f32 depth holds a far / near ratio of at most {}, so its frustum (corners {} degrees off its axis) needs every surface at least {} m away",
        rounded(distance, false),
        rounded(far, true),
        num(MAX_DEPTH_RATIO),
        rounded(cos.acos().to_degrees(), false),
        rounded(far / MAX_DEPTH_RATIO / cos, true),
    ))
}

/// Sets every light's shadow depth range for the scene as it stands, by the rule loading
/// applies: after the camera or a light has moved, each range must still reach the farthest
/// point the camera traces and start before the nearest surface. An error, and the scene
/// unchanged, when a surface is too near a light for f32 depth (naming the light, `light 2:`,
/// in a scene of several).
pub fn refit_shadow_range(scene: &mut Scene) -> Result<(), String> {
    let several = scene.light_count() > 1;
    let ranges = scene
        .lights()
        .enumerate()
        .map(|(k, light)| {
            let nearest = light
                .kind
                .position()
                .and_then(|p| nearest_surface(&scene.primitives, scene.glass.as_ref(), p));
            resolvable_shadow_planes(&light.kind, &scene.camera, nearest).map_err(|why| {
                if several {
                    format!("light {k}: {why}")
                } else {
                    why
                }
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    for (light, (near, far)) in scene.lights_mut().zip(ranges) {
        (light.near, light.far) = (near, far);
    }
    Ok(())
}
