//! The failure cases of docs/technique.md section 7 as sweeps: a shipped scene and a pure function
//! from a sweep position t in [0, 1] (plus a small motion for the temporal figure) to the
//! scene moved there.

use super::outdoor_cases::{set_sun_elevation, sun_placed_by_direction};
use epigraph_scene::light::LightKind;
use epigraph_scene::medium::Phase;
use epigraph_scene::ranges::refit_shadow_range;
use epigraph_scene::Scene;
use glam::{DQuat, DVec3};

/// How a case moves its scene over the sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Sweep {
    /// The light's screen position crosses the right border: NDC x from `from` to `to` at a
    /// fixed depth `distance` in front of the camera.
    LightAcrossBorder {
        /// NDC x at t = 0.
        from: f64,
        /// NDC x at t = 1.
        to: f64,
        /// Distance along the view axis.
        distance: f64,
    },
    /// The light moves along the view axis from `from` in front of the camera to `to`
    /// (negative: behind), `height` above the axis, crossing the camera's w = 0 plane.
    LightAlongViewAxis {
        /// Signed distance along the view direction at t = 0.
        from: f64,
        /// Signed distance at t = 1.
        to: f64,
        /// Offset along the camera's up vector.
        height: f64,
    },
    /// The direction towards a directional light turns from the view direction over the
    /// camera's up vector, `from` to `to` degrees: at 90 the sun lies on the camera's w = 0
    /// plane, beyond it behind the camera.
    SunOverTheCamera {
        /// Angle from the view direction at t = 0, degrees.
        from: f64,
        /// Angle at t = 1, degrees.
        to: f64,
    },
    /// The camera turns about the spot light's apex so the angle between the cone axis and
    /// the apex-to-camera direction goes from `from` to `to` times the cone half-angle.
    CameraAcrossCone {
        /// Angle at t = 0 over the half-angle.
        from: f64,
        /// Angle at t = 1 over the half-angle.
        to: f64,
    },
    /// The camera moves through the spot light's projection plane (through the apex,
    /// normal to the axis), `offset` beside the apex: signed distance from `from` to `to`.
    CameraThroughLightPlane {
        /// Signed distance to the plane at t = 0 (positive: in front of the light).
        from: f64,
        /// Signed distance at t = 1.
        to: f64,
        /// Distance from the apex within the plane.
        offset: f64,
    },
    /// The camera looks straight at a positional light from a distance going from `from` to
    /// `to` (geometrically), along the scene's original viewing direction.
    TowardsTheLight {
        /// Distance at t = 0.
        from: f64,
        /// Distance at t = 1.
        to: f64,
    },
    /// The camera approaches `point` along `direction` (unit, from the point towards the
    /// camera), looking at it, from distance `from` to `to` (geometrically).
    CameraToPoint {
        /// The point looked at.
        point: [f64; 3],
        /// Unit direction from the point to the camera.
        direction: [f64; 3],
        /// Distance at t = 0.
        from: f64,
        /// Distance at t = 1.
        to: f64,
    },
    /// The camera rolls about its view direction from `from` to `to` degrees.
    CameraRoll {
        /// Roll at t = 0, degrees.
        from: f64,
        /// Roll at t = 1, degrees.
        to: f64,
    },
    /// Every scattering coefficient scaled by a factor from `from` to `to` (geometrically).
    Density {
        /// Factor at t = 0.
        from: f64,
        /// Factor at t = 1.
        to: f64,
    },
    /// Henyey-Greenstein Mie phase with g from `from` to `to`.
    Anisotropy {
        /// g at t = 0.
        from: f64,
        /// g at t = 1.
        to: f64,
    },
    /// The direction of a directional light turns about the world's up axis (its azimuth)
    /// by `from` to `to` degrees from the scene's.
    SunAzimuth {
        /// Turn at t = 0, degrees.
        from: f64,
        /// Turn at t = 1, degrees.
        to: f64,
    },
    /// The camera and the point it looks at move together by `t` times `by` (metres).
    CameraShift {
        /// Offset at t = 1.
        by: [f64; 3],
    },
    /// A positional light (and its shadow target) moves by `t` times `by` (metres).
    LightShift {
        /// Offset at t = 1.
        by: [f64; 3],
    },
    /// The sun of an atmosphere scene moves along its day's path, in the afternoon, so that
    /// its elevation goes from `from` to `to` degrees (negative: below the horizon): the time
    /// of day places it, so the sky's sun and the light agree.
    SunElevation {
        /// Elevation at t = 0, degrees.
        from: f64,
        /// Elevation at t = 1, degrees.
        to: f64,
    },
    /// The camera and the point it looks at move together along the scene's view direction,
    /// `from` to `to` metres (negative: backwards).
    CameraAlongView {
        /// Distance at t = 0.
        from: f64,
        /// Distance at t = 1.
        to: f64,
    },
}

/// One failure case: which item of docs/technique.md section 7, from which scene, how it moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// Name in the report.
    pub name: &'static str,
    /// Item of docs/technique.md section 7 it exercises.
    pub item: u32,
    /// Scene file stem in `graphs/scenes/`.
    pub scene: &'static str,
    /// The sweep.
    pub sweep: Sweep,
}

/// Sweep-parameter step of the small motion the temporal figure compares across.
pub const MOTION: f64 = 0.02;

/// Every indoor case, in report order: the failure cases of section 7 on the analytic
/// scenes, then one case per corpus scene (docs/corpus.md), a small move of its camera or
/// light. The outdoor ones follow in [`OUTDOOR_CASES`](super::OUTDOOR_CASES).
pub const CASES: &[Case] = &[
    Case {
        name: "light_across_screen_border",
        item: 1,
        scene: "point_room",
        sweep: Sweep::LightAcrossBorder {
            from: 0.9,
            to: 1.1,
            distance: 6.0,
        },
    },
    Case {
        name: "sun_through_camera_w0_plane",
        item: 2,
        scene: "sun_occluders",
        sweep: Sweep::SunOverTheCamera {
            from: 70.0,
            to: 110.0,
        },
    },
    Case {
        name: "light_behind_camera",
        item: 3,
        scene: "unshadowed_point_floor",
        sweep: Sweep::LightAlongViewAxis {
            from: 3.0,
            to: -3.0,
            height: 0.5,
        },
    },
    Case {
        name: "camera_across_spot_cone",
        item: 4,
        scene: "spot_colonnade",
        sweep: Sweep::CameraAcrossCone { from: 0.6, to: 1.4 },
    },
    Case {
        name: "camera_through_light_plane",
        item: 4,
        scene: "spot_colonnade",
        sweep: Sweep::CameraThroughLightPlane {
            from: 1.0,
            to: -1.0,
            offset: 8.0,
        },
    },
    Case {
        name: "looking_at_the_light",
        item: 5,
        scene: "unshadowed_point_floor",
        sweep: Sweep::TowardsTheLight { from: 8.0, to: 0.4 },
    },
    Case {
        name: "light_on_the_view_axis",
        item: 6,
        scene: "unshadowed_point_floor",
        sweep: Sweep::LightAlongViewAxis {
            from: -4.0,
            to: -0.5,
            height: 0.0,
        },
    },
    Case {
        name: "short_traces",
        item: 7,
        scene: "spot_colonnade",
        // Down onto the lit ground between two columns' shadows.
        sweep: Sweep::CameraToPoint {
            point: [1.0, 0.0, 5.0],
            direction: [0.0, 1.0, 0.0],
            from: 2.0,
            to: 0.12,
        },
    },
    Case {
        name: "camera_roll_across_the_seam",
        item: 8,
        scene: "spot_colonnade",
        sweep: Sweep::CameraRoll {
            from: 0.0,
            to: 90.0,
        },
    },
    Case {
        name: "thin_occluders",
        item: 9,
        scene: "spot_colonnade",
        // Back along the view from the colonnade (from the scene's target to its camera) to
        // 30 m, 0.3 m above the ground, where a column is about a pixel wide at 96 x 54.
        sweep: Sweep::CameraToPoint {
            point: [0.0, 3.5, 0.0],
            direction: [0.0, -0.106_533_1, 0.994_309_2],
            from: 14.08,
            to: 30.0,
        },
    },
    Case {
        name: "extreme_density",
        item: 10,
        scene: "spot_colonnade",
        sweep: Sweep::Density {
            from: 1e-3,
            to: 30.0,
        },
    },
    Case {
        name: "extreme_anisotropy",
        item: 10,
        scene: "spot_colonnade",
        sweep: Sweep::Anisotropy {
            from: -0.9,
            to: 0.95,
        },
    },
    Case {
        name: "corpus_room_window_sun_turn",
        item: 2,
        scene: "room_window",
        // The epipole far below the screen; the sun's patch slides across the floor.
        sweep: Sweep::SunAzimuth {
            from: -5.0,
            to: 5.0,
        },
    },
    Case {
        name: "corpus_louvre_wall_lamp_shift",
        item: 9,
        scene: "louvre_wall",
        // The lamp behind the slats moves 1 m along the wall: every thin shaft slides.
        sweep: Sweep::LightShift {
            by: [1.0, 0.0, 0.0],
        },
    },
    Case {
        name: "corpus_great_hall_walk",
        item: 9,
        scene: "great_hall",
        // 6 m down the nave, the far tracery a pixel or two wide.
        sweep: Sweep::CameraShift {
            by: [0.0, 0.0, -6.0],
        },
    },
    Case {
        name: "corpus_foliage_screen_sun_turn",
        item: 9,
        scene: "foliage_screen",
        // The shafts through the cut-out leaves swing with the sun.
        sweep: Sweep::SunAzimuth {
            from: -4.0,
            to: 4.0,
        },
    },
    Case {
        name: "corpus_light_off_screen_border",
        item: 1,
        scene: "light_off_screen",
        // The bulb 0.7 m ahead stays just outside the right border.
        sweep: Sweep::LightAcrossBorder {
            from: 1.05,
            to: 1.2,
            distance: 0.7,
        },
    },
    Case {
        name: "corpus_inside_shaft_step_out",
        item: 4,
        scene: "inside_shaft",
        // From the axis of the 3 m sun shaft to beyond its edge.
        sweep: Sweep::CameraShift {
            by: [2.0, 0.0, 0.0],
        },
    },
];

/// `count` sweep positions spread evenly over [0, 1 - MOTION], so each has its moved frame
/// inside the sweep.
pub fn positions(count: usize) -> Vec<f64> {
    match count {
        0 => Vec::new(),
        1 => vec![0.5],
        _ => (0..count)
            .map(|i| i as f64 / (count - 1) as f64 * (1.0 - MOTION))
            .collect(),
    }
}

fn lerp(a: f64, b: f64, t: f64) -> f64 {
    a + (b - a) * t
}

fn geometric(a: f64, b: f64, t: f64) -> f64 {
    a * (b / a).powf(t)
}

/// The camera's right and up unit vectors.
fn camera_basis(scene: &Scene) -> (DVec3, DVec3) {
    let f = scene.camera.forward();
    let right = f.cross(scene.camera.up).normalize();
    (right, right.cross(f))
}

/// Moves a positional light (and its shadow target, rigidly) to `to`.
fn move_light(scene: &mut Scene, to: DVec3) {
    match &mut scene.light.kind {
        LightKind::Point {
            position, target, ..
        }
        | LightKind::Spot {
            position, target, ..
        } => {
            *target += to - *position;
            *position = to;
        }
        LightKind::Directional { .. } => {}
    }
}

/// Moves the camera to `to`, keeping what it looks at and choosing an up vector that is not
/// parallel to the view.
fn move_camera(scene: &mut Scene, to: DVec3, target: DVec3) {
    scene.camera.position = to;
    scene.camera.target = target;
    let forward = (target - to).normalize();
    scene.camera.up = if forward.dot(DVec3::Y).abs() > 0.99 {
        DVec3::Z
    } else {
        DVec3::Y
    };
}

impl Case {
    /// `base` moved to sweep position `t` (any real; the sweep spans [0, 1]) for a screen of
    /// aspect `aspect` (width over height), its light's shadow range fitted to the move as
    /// loading fits it; an error where no range fits (a surface too near the light).
    pub fn scene_at(&self, base: &Scene, t: f64, aspect: f64) -> Result<Scene, String> {
        let mut s = base.clone();
        let cam = base.camera;
        match self.sweep {
            Sweep::LightAcrossBorder { from, to, distance } => {
                let (right, _) = camera_basis(base);
                let x = lerp(from, to, t) * (cam.fov_y * 0.5).tan() * aspect * distance;
                move_light(&mut s, cam.position + cam.forward() * distance + right * x);
            }
            Sweep::LightAlongViewAxis { from, to, height } => {
                let (_, up) = camera_basis(base);
                let along = cam.forward() * lerp(from, to, t);
                move_light(&mut s, cam.position + along + up * height);
            }
            Sweep::SunOverTheCamera { from, to } => {
                if let LightKind::Directional { direction, .. } = &mut s.light.kind {
                    let (right, _) = camera_basis(base);
                    let angle = lerp(from, to, t).to_radians();
                    *direction = -(DQuat::from_axis_angle(right, angle) * cam.forward());
                }
            }
            Sweep::CameraAcrossCone { from, to } => {
                if let LightKind::Spot {
                    position,
                    cone_half_angle,
                    ..
                } = base.light.kind
                {
                    let axis = base.light.kind.axis();
                    let offset = cam.position - position;
                    // Turn in the plane of the axis and the camera, so the camera keeps its side.
                    let normal = axis.cross(offset).try_normalize().unwrap_or(DVec3::X);
                    let angle = lerp(from, to, t) * cone_half_angle;
                    let dir = DQuat::from_axis_angle(normal, angle) * axis;
                    let distance = offset.length();
                    move_camera(&mut s, position + dir * distance, cam.target);
                }
            }
            Sweep::CameraThroughLightPlane { from, to, offset } => {
                if let Some(apex) = base.light.kind.position() {
                    let axis = base.light.kind.axis();
                    let side = axis.cross(DVec3::Y).normalize();
                    let eye = apex + side * offset + axis * lerp(from, to, t);
                    move_camera(&mut s, eye, cam.target);
                }
            }
            Sweep::TowardsTheLight { from, to } => {
                if let Some(light) = base.light.kind.position() {
                    let distance = geometric(from, to, t);
                    move_camera(&mut s, light - cam.forward() * distance, light);
                }
            }
            Sweep::CameraToPoint {
                point,
                direction,
                from,
                to,
            } => {
                let point = DVec3::from_array(point);
                let eye = point + DVec3::from_array(direction) * geometric(from, to, t);
                move_camera(&mut s, eye, point);
            }
            Sweep::CameraRoll { from, to } => {
                let (_, up) = camera_basis(base);
                let roll = DQuat::from_axis_angle(cam.forward(), lerp(from, to, t).to_radians());
                s.camera.up = roll * up;
            }
            Sweep::Density { from, to } => {
                let k = geometric(from, to, t);
                s.medium.rayleigh = base.medium.rayleigh * k;
                s.medium.mie = base.medium.mie * k;
                s.medium.mie_absorption = base.medium.mie_absorption * k;
            }
            Sweep::Anisotropy { from, to } => {
                s.medium.mie_phase = Phase::HenyeyGreenstein(lerp(from, to, t));
            }
            Sweep::SunAzimuth { from, to } => {
                if let LightKind::Directional { direction, .. } = &mut s.light.kind {
                    let turn = DQuat::from_rotation_y(lerp(from, to, t).to_radians());
                    *direction = turn * *direction;
                }
            }
            Sweep::CameraShift { by } => {
                let by = DVec3::from_array(by) * t;
                move_camera(&mut s, cam.position + by, cam.target + by);
            }
            Sweep::LightShift { by } => {
                if let Some(light) = base.light.kind.position() {
                    move_light(&mut s, light + DVec3::from_array(by) * t);
                }
            }
            Sweep::SunElevation { from, to } => {
                set_sun_elevation(&mut s, lerp(from, to, t).to_radians())
                    .map_err(|why| format!("{} at t = {t}: {why}", self.name))?;
            }
            Sweep::CameraAlongView { from, to } => {
                let by = cam.forward() * lerp(from, to, t);
                s.camera.position = cam.position + by;
                s.camera.target = cam.target + by;
            }
        }
        if matches!(
            self.sweep,
            Sweep::SunOverTheCamera { .. } | Sweep::SunAzimuth { .. }
        ) {
            sun_placed_by_direction(&mut s);
        }
        refit_shadow_range(&mut s).map_err(|why| format!("{} at t = {t}: {why}", self.name))?;
        Ok(s)
    }
}

#[cfg(test)]
#[path = "cases_tests.rs"]
mod tests;
