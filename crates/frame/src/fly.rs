//! The fly camera (yaw and pitch from mouse drags, WASD/QE moves) and the light's moves,
//! shared by the window viewer and the web page.

use epigraph_scene::camera::Camera;
use epigraph_scene::light::{Light, LightKind};
use glam::DVec3;

/// Steepest look up or down: short of the poles, where the up hint is parallel to the view.
const MAX_PITCH: f64 = 1.55;

/// Radians per pixel of mouse drag.
pub const LOOK_PER_PIXEL: f64 = 0.004;

/// Direction of a yaw (about +Y, 0 looks down -Z) and a pitch (up positive).
fn direction(yaw: f64, pitch: f64) -> DVec3 {
    DVec3::new(
        pitch.cos() * yaw.sin(),
        pitch.sin(),
        -pitch.cos() * yaw.cos(),
    )
}

/// Yaw and pitch of a unit direction.
fn angles(forward: DVec3) -> (f64, f64) {
    (
        forward.x.atan2(-forward.z),
        forward.y.clamp(-1.0, 1.0).asin(),
    )
}

/// Turns the camera by `yaw` and `pitch` radians, keeping the distance to its target.
pub fn look(camera: &mut Camera, yaw: f64, pitch: f64) {
    let offset = camera.target - camera.position;
    let (y, p) = angles(offset.normalize_or(DVec3::NEG_Z));
    let p = (p + pitch).clamp(-MAX_PITCH, MAX_PITCH);
    camera.target = camera.position + direction(y + yaw, p) * offset.length().max(1e-3);
}

/// Moves the camera (and its target) by `forward` along the view, `right` across it and
/// `up` along world +Y.
pub fn fly(camera: &mut Camera, forward: f64, right: f64, up: f64) {
    let ahead = camera.forward();
    let side = ahead.cross(DVec3::Y).normalize_or(DVec3::X);
    let by = ahead * forward + side * right + DVec3::Y * up;
    camera.position += by;
    camera.target += by;
}

/// A first moving speed, in scene units per second: a tenth of the view's reach.
pub fn initial_speed(camera: &Camera) -> f64 {
    (camera.far * 0.1).max(0.1)
}

/// Moves a point or spot light and its target by `by`; turns a directional light by `by.x`
/// radians of yaw and `by.y` of pitch.
pub fn move_light(light: &mut Light, by: DVec3) {
    match &mut light.kind {
        LightKind::Point {
            position, target, ..
        }
        | LightKind::Spot {
            position, target, ..
        } => {
            *position += by;
            *target += by;
        }
        LightKind::Directional { direction: d, .. } => {
            let (yaw, pitch) = angles(*d);
            let pitch = (pitch + by.y).clamp(-MAX_PITCH, MAX_PITCH);
            *d = direction(yaw + by.x, pitch);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn camera() -> Camera {
        Camera {
            position: DVec3::new(1.0, 2.0, 3.0),
            target: DVec3::new(1.0, 2.0, -1.0),
            up: DVec3::Y,
            fov_y: 1.0,
            near: 0.1,
            far: 50.0,
        }
    }

    #[test]
    fn a_quarter_turn_looks_to_the_right_at_the_same_distance() {
        let mut c = camera();
        look(&mut c, std::f64::consts::FRAC_PI_2, 0.0);
        let offset = c.target - c.position;
        assert!(
            (offset - DVec3::new(4.0, 0.0, 0.0)).length() < 1e-9,
            "{offset}"
        );
    }

    #[test]
    fn pitch_stops_short_of_straight_up() {
        let mut c = camera();
        look(&mut c, 0.0, 10.0);
        assert!((c.forward().y - MAX_PITCH.sin()).abs() < 1e-9);
    }

    #[test]
    fn flying_forward_moves_eye_and_target_along_the_view() {
        let mut c = camera();
        fly(&mut c, 2.0, 1.0, 0.5);
        assert!(
            (c.position - DVec3::new(2.0, 2.5, 1.0)).length() < 1e-9,
            "{}",
            c.position
        );
        assert!((c.target - DVec3::new(2.0, 2.5, -3.0)).length() < 1e-9);
    }
}
