//! Slice origin and direction in shadow-map UV (S x 1 `rgba32float`: origin.uv, direction.uv)
//! by the plane-intersection method, in f64: the slice plane holds the camera, the direction
//! to the light and the direction to the slice's exit; its line in the light's projection
//! plane is the slice's 1D height map.

use super::INVALID_NDC;
use glam::{DMat4, DVec2, DVec3, DVec4, Vec2};

/// Below this, a cross product of unit vectors counts as zero (the planes are degenerate).
const DEGENERATE: f64 = 1e-6;

/// The shadow-casting light, in world space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShadowLight {
    /// A spot light: apex, unit axis (the way it shines) and cosine of the cone half-angle.
    Spot {
        /// Apex.
        position: DVec3,
        /// Unit direction the light shines along.
        axis: DVec3,
        /// Cosine of the half-angle.
        cos_half_angle: f64,
    },
    /// A directional light: unit direction the light travels.
    Directional {
        /// Unit direction the light travels.
        direction: DVec3,
    },
}

impl ShadowLight {
    /// The light's projection axis (normal of its projection plane).
    fn axis(&self) -> DVec3 {
        match *self {
            ShadowLight::Spot { axis, .. } => axis,
            ShadowLight::Directional { direction } => direction,
        }
    }
}

/// What the slice-UV rule needs besides the exit point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SliceUvInputs {
    /// Camera position in world space.
    pub camera_position: DVec3,
    /// Camera NDC -> world (depth in [0, 1]).
    pub camera_inv_view_proj: DMat4,
    /// World -> shadow-map clip space.
    pub light_view_proj: DMat4,
    /// The light.
    pub light: ShadowLight,
    /// Shadow-map resolution in texels (the direction is one texel along its major axis).
    pub shadow_size: u32,
}

/// Where a slice's rays start in the shadow map and which way they go.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SliceUv {
    /// Start in shadow-map UV (origin top left).
    pub origin: DVec2,
    /// One step: one texel along the major axis, pointing away from the epipole.
    pub direction: DVec2,
}

impl SliceUv {
    /// The `rgba32float` texel; invalid slices have a zero direction.
    pub fn texel(uv: Option<SliceUv>) -> [f32; 4] {
        match uv {
            Some(s) => [
                s.origin.x as f32,
                s.origin.y as f32,
                s.direction.x as f32,
                s.direction.y as f32,
            ],
            None => [INVALID_NDC, INVALID_NDC, 0.0, 0.0],
        }
    }
}

/// Shadow-map UV of a world point (top-left origin).
pub fn shadow_uv(light_view_proj: &DMat4, p: DVec3) -> DVec2 {
    let clip = *light_view_proj * p.extend(1.0);
    let ndc = clip.truncate().truncate() / clip.w;
    DVec2::new(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5)
}

/// The world-space direction from the camera through a screen point.
pub fn view_direction(inputs: &SliceUvInputs, ndc: Vec2) -> DVec3 {
    let p = inputs.camera_inv_view_proj * DVec4::new(ndc.x as f64, ndc.y as f64, 0.5, 1.0);
    (p.truncate() / p.w - inputs.camera_position).normalize()
}

/// Slice UV for the slice whose exit is at `exit_ndc` on screen.
pub fn slice_uv(exit_ndc: Vec2, inputs: &SliceUvInputs) -> Option<SliceUv> {
    slice_uv_towards(view_direction(inputs, exit_ndc), inputs)
}

/// Slice UV for the slice containing the view direction `to_exit` (unit, world space).
pub fn slice_uv_towards(to_exit: DVec3, inputs: &SliceUvInputs) -> Option<SliceUv> {
    let c = inputs.camera_position;
    let a = inputs.light.axis();
    let to_light = match inputs.light {
        ShadowLight::Spot { position, .. } => (position - c).normalize_or_zero(),
        ShadowLight::Directional { direction } => -direction,
    };
    let plane_normal = to_exit.cross(to_light);
    if plane_normal.length() < DEGENERATE {
        return None;
    }
    let n = plane_normal.normalize();
    // Oriented so that moving along a slice ray away from the epipole moves along +d.
    let d = n.cross(a);
    if d.length() < DEGENERATE {
        return None;
    }
    let d = d.normalize();
    let (origin, on_plane) = match inputs.light {
        ShadowLight::Directional { .. } => (c, c),
        ShadowLight::Spot {
            position,
            cos_half_angle,
            ..
        } => {
            let centre = position + a;
            // The point of the slice plane on the projection plane nearest its centre.
            let towards = n - a * n.dot(a);
            let p0 = centre - towards * (a.dot(n) / towards.length_squared());
            let to_camera = c - position;
            let inside =
                to_camera.dot(a) > 0.0 && to_camera.dot(a) >= to_camera.length() * cos_half_angle;
            if inside {
                (c, p0)
            } else {
                let radius = (1.0 - cos_half_angle * cos_half_angle).sqrt() / cos_half_angle;
                let v = p0 - centre;
                let half_b = v.dot(d);
                let disc = half_b * half_b - v.length_squared() + radius * radius;
                if disc < 0.0 {
                    return None;
                }
                (p0 + d * (-half_b - disc.sqrt()), p0)
            }
        }
    };
    let m = inputs.light_view_proj;
    let w = (m * on_plane.extend(1.0)).w;
    let step = (m * d.extend(0.0)).truncate().truncate() / w;
    let step = DVec2::new(step.x * 0.5, -step.y * 0.5);
    let major = step.x.abs().max(step.y.abs());
    if major < DEGENERATE {
        return None;
    }
    Some(SliceUv {
        origin: shadow_uv(&m, origin),
        direction: step / (major * inputs.shadow_size as f64),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const SIZE: u32 = 512;

    fn spot_inputs(camera: DVec3) -> SliceUvInputs {
        let half = std::f64::consts::FRAC_PI_6;
        let position = DVec3::new(0.0, 0.0, 0.0);
        let axis = DVec3::new(0.0, 0.0, -1.0);
        let view = DMat4::look_to_rh(position, axis, DVec3::Y);
        let proj = DMat4::perspective_rh(2.0 * half, 1.0, 0.1, 100.0);
        let cam_view = DMat4::look_to_rh(camera, DVec3::new(0.0, 0.0, -1.0), DVec3::Y);
        let cam_proj = DMat4::perspective_rh(1.0, 16.0 / 9.0, 0.1, 100.0);
        SliceUvInputs {
            camera_position: camera,
            camera_inv_view_proj: (cam_proj * cam_view).inverse(),
            light_view_proj: proj * view,
            light: ShadowLight::Spot {
                position,
                axis,
                cos_half_angle: half.cos(),
            },
            shadow_size: SIZE,
        }
    }

    /// Points along the exit ray, inside the cone, project onto origin + t * direction with
    /// t growing along the ray; returns the largest distance off the line, in texels.
    fn off_line_texels(uv: &SliceUv, inputs: &SliceUvInputs, to_exit: DVec3) -> f64 {
        let mut worst = 0.0f64;
        let mut last_t = f64::NEG_INFINITY;
        for k in 1..200 {
            let p = inputs.camera_position + to_exit * (k as f64 * 0.25);
            let rel = p - DVec3::ZERO;
            if let ShadowLight::Spot { cos_half_angle, .. } = inputs.light {
                if rel.dot(DVec3::NEG_Z) < rel.length() * cos_half_angle {
                    continue;
                }
            }
            let q = shadow_uv(&inputs.light_view_proj, p) - uv.origin;
            let dir = uv.direction.normalize();
            let t = q.dot(dir);
            assert!(
                t >= last_t - 1e-12,
                "t goes backwards at step {k}: {t} < {last_t}"
            );
            last_t = t;
            worst = worst.max(q.perp_dot(dir).abs() * SIZE as f64);
        }
        assert!(
            last_t > f64::NEG_INFINITY,
            "no sample of the ray was inside the cone"
        );
        worst
    }

    #[test]
    fn camera_inside_the_cone_starts_at_its_own_projection() {
        let inputs = spot_inputs(DVec3::new(0.3, -0.2, -4.0));
        let to_exit = DVec3::new(0.2, 0.1, -1.0).normalize();
        let uv = slice_uv_towards(to_exit, &inputs).unwrap();
        let own = shadow_uv(&inputs.light_view_proj, inputs.camera_position);
        assert!((uv.origin - own).length() < 1e-12, "{} vs {own}", uv.origin);
        // One texel along the major axis.
        let major = uv.direction.x.abs().max(uv.direction.y.abs());
        assert!((major * SIZE as f64 - 1.0).abs() < 1e-12);
        assert!(off_line_texels(&uv, &inputs, to_exit) < 1e-6);
    }

    #[test]
    fn camera_outside_the_cone_starts_on_the_cone_side() {
        // Beside the cone, looking across it.
        let inputs = spot_inputs(DVec3::new(-6.0, 0.5, -3.0));
        let to_exit = DVec3::new(1.0, -0.05, -0.3).normalize();
        let uv = slice_uv_towards(to_exit, &inputs).unwrap();
        // The cone's footprint is the circle inscribed in the map: radius 0.5 round (0.5, 0.5).
        let r = (uv.origin - DVec2::splat(0.5)).length();
        assert!(
            (r - 0.5).abs() < 1e-9,
            "origin {} is {r} from the centre",
            uv.origin
        );
        assert!(off_line_texels(&uv, &inputs, to_exit) < 1e-6);
    }

    #[test]
    fn camera_beside_the_light_on_its_plane_is_handled_by_the_cone() {
        // z = 0 is the plane through the apex: projecting the camera would divide by zero.
        let inputs = spot_inputs(DVec3::new(2.0, 0.0, 0.0));
        let to_exit = DVec3::new(-0.4, 0.1, -1.0).normalize();
        let uv = slice_uv_towards(to_exit, &inputs).unwrap();
        assert!(uv.origin.is_finite());
        let r = (uv.origin - DVec2::splat(0.5)).length();
        assert!((r - 0.5).abs() < 1e-9, "{r}");
        assert!(off_line_texels(&uv, &inputs, to_exit) < 1e-6);
    }

    #[test]
    fn slice_plane_missing_the_cone_is_invalid() {
        // Camera on the x axis beside the apex: the slice plane holds the x axis and meets
        // the projection plane z = -1 in the line y = dy / dz; the cone's radius is tan 30°.
        let inputs = spot_inputs(DVec3::new(5.0, 0.0, 0.0));
        let miss = DVec3::new(0.0, 1.0, -1.0).normalize();
        assert_eq!(slice_uv_towards(miss, &inputs), None);
        let hit = DVec3::new(0.0, 0.55, -1.0).normalize();
        assert!(slice_uv_towards(hit, &inputs).is_some());
    }

    #[test]
    fn degenerate_planes_are_invalid() {
        // Exit direction straight at the light: no plane.
        let inputs = spot_inputs(DVec3::new(0.0, 0.0, -4.0));
        assert_eq!(slice_uv_towards(DVec3::Z, &inputs), None);
        // Camera on the apex plane, exit direction in it: slice plane parallel to the
        // projection plane, no line of intersection.
        let side = spot_inputs(DVec3::new(3.0, 0.0, 0.0));
        assert_eq!(slice_uv_towards(DVec3::Y, &side), None);
    }

    #[test]
    fn directional_light_starts_at_the_camera_and_follows_the_ray() {
        let direction = DVec3::new(0.3, -1.0, 0.2).normalize();
        let view = DMat4::look_to_rh(DVec3::ZERO, direction, DVec3::Z);
        let proj = DMat4::orthographic_rh(-20.0, 20.0, -20.0, 20.0, -50.0, 50.0);
        let camera = DVec3::new(1.0, 2.0, 3.0);
        let cam = DMat4::perspective_rh(1.0, 1.5, 0.1, 100.0)
            * DMat4::look_to_rh(camera, DVec3::NEG_Z, DVec3::Y);
        let inputs = SliceUvInputs {
            camera_position: camera,
            camera_inv_view_proj: cam.inverse(),
            light_view_proj: proj * view,
            light: ShadowLight::Directional { direction },
            shadow_size: SIZE,
        };
        let exit = Vec2::new(0.9, -0.6);
        let uv = slice_uv(exit, &inputs).unwrap();
        let own = shadow_uv(&inputs.light_view_proj, camera);
        assert!((uv.origin - own).length() < 1e-12);
        let to_exit = view_direction(&inputs, exit);
        assert!(off_line_texels(&uv, &inputs, to_exit) < 1e-6);
        // Looking straight along the light: the exit is the epipole, no plane.
        assert_eq!(slice_uv_towards(direction, &inputs), None);
    }

    #[test]
    fn invalid_slices_have_a_zero_direction() {
        assert_eq!(SliceUv::texel(None)[2..], [0.0, 0.0]);
    }
}
