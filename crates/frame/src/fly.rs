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

/// Light moves per second of a held key: this fraction of the fly speed for a point or spot
/// light, radians for a directional one.
pub const LIGHT_SPEED: f64 = 0.5;

/// Fraction of the fly speed a point or spot light moves per pixel of a light drag.
pub const LIGHT_PER_PIXEL: f64 = 0.01;

fn directional(light: &Light) -> bool {
    matches!(light.kind, LightKind::Directional { .. })
}

/// Moves the light for `seconds` of held keys at fly speed `speed`: `across` (right minus
/// left arrow), `up` (PgUp minus PgDn) and `along` (down minus up arrow), each -1, 0 or 1. A
/// point or spot light moves along world x, y and z; a directional one turns (across: yaw,
/// up minus along: pitch).
pub fn step_light(light: &mut Light, [across, up, along]: [f64; 3], speed: f64, seconds: f64) {
    let by = if directional(light) {
        DVec3::new(across, up - along, 0.0) * LIGHT_SPEED * seconds
    } else {
        DVec3::new(across, up, along) * speed * LIGHT_SPEED * seconds
    };
    move_light(light, by);
}

/// Moves the light by a drag of `dx`, `dy` pixels at fly speed `speed`: a point or spot light
/// across and along the ground (world x and z), a directional one turned as the camera turns.
pub fn drag_light(light: &mut Light, dx: f64, dy: f64, speed: f64) {
    let by = if directional(light) {
        DVec3::new(dx, -dy, 0.0) * LOOK_PER_PIXEL
    } else {
        DVec3::new(dx, 0.0, dy) * speed * LIGHT_PER_PIXEL
    };
    move_light(light, by);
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

    fn light(kind: LightKind) -> Light {
        Light {
            kind,
            radiance: DVec3::ONE,
            near: 0.1,
            far: 50.0,
            casts_shadows: true,
        }
    }

    #[test]
    fn a_light_drag_moves_a_spot_across_the_ground_and_turns_the_sun() {
        let mut spot = light(LightKind::Spot {
            position: DVec3::new(0.0, 9.0, -9.0),
            target: DVec3::ZERO,
            cone_half_angle: 0.5,
        });
        // 60 pixels across and 20 down at 6 units a second: 0.01 of the speed per pixel.
        drag_light(&mut spot, 60.0, 20.0, 6.0);
        let LightKind::Spot {
            position, target, ..
        } = spot.kind
        else {
            unreachable!()
        };
        assert!(
            (position - DVec3::new(3.6, 9.0, -7.8)).length() < 1e-9,
            "{position}"
        );
        assert!(
            (target - DVec3::new(3.6, 0.0, 1.2)).length() < 1e-9,
            "{target}"
        );
        let mut sun = light(LightKind::Directional {
            direction: DVec3::NEG_Z,
            shadow_center: DVec3::ZERO,
            shadow_extent: 10.0,
        });
        // A horizontal drag turns it as it turns the camera, whatever the speed.
        drag_light(&mut sun, 100.0, 0.0, 6.0);
        let turned = sun.kind.axis();
        let yaw = 100.0 * LOOK_PER_PIXEL;
        assert!(
            (turned - DVec3::new(yaw.sin(), 0.0, -yaw.cos())).length() < 1e-9,
            "{turned}"
        );
    }

    #[test]
    fn held_light_keys_move_half_the_fly_speed_per_second() {
        let mut point = light(LightKind::Point {
            position: DVec3::ZERO,
            target: DVec3::X,
            shadow_fov: 1.0,
        });
        // Right arrow and PgUp for a quarter second at 4 units a second.
        step_light(&mut point, [1.0, 1.0, 0.0], 4.0, 0.25);
        let at = point.kind.position().unwrap();
        assert!((at - DVec3::new(0.5, 0.5, 0.0)).length() < 1e-9, "{at}");
    }
}
