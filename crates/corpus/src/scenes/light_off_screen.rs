//! `light_off_screen`: a desk against a wall, a bare bulb hanging just beyond the right edge
//! of the view (its screen position about x = 1.12, y = 0.45 in NDC), a monitor, books and a
//! slotted file organiser between it and the wall. Probes the epipole just outside the
//! screen, where slices from it fan across the whole frame, at desk scale (1 m).

use super::{Content, CorpusScene};
use crate::document::{CameraSpec, LightSpec, MaterialSpec};
use crate::geometry::Geometry;
use crate::parts::{shelving, table};
use crate::scene_file::{MediumSpec, SceneFileSpec};
use glam::DVec3;

/// Where the bulb appears: NDC x and y (16:9), at this distance along the view.
const LIGHT_NDC: [f64; 2] = [1.12, 0.45];
const LIGHT_DEPTH: f64 = 0.7;
const ASPECT: f64 = 16.0 / 9.0;
/// Height of the desk top.
const DESK: f64 = 0.76;

const CAMERA: CameraSpec = CameraSpec {
    position: DVec3::new(-0.3, 1.05, 0.75),
    target: DVec3::new(0.1, 0.82, -0.25),
    fov_y_degrees: 55.0,
    near: 0.02,
    far: 6.0,
};

const WALL: MaterialSpec = MaterialSpec::plain("wall paint", [0.72, 0.7, 0.66]);
const FLOOR: MaterialSpec = MaterialSpec::plain("carpet", [0.3, 0.3, 0.32]);
const BIRCH: MaterialSpec = MaterialSpec::plain("birch ply", [0.66, 0.55, 0.4]);
const PLASTIC: MaterialSpec = MaterialSpec::plain("black plastic", [0.06, 0.06, 0.07]);
const PAPER: MaterialSpec = MaterialSpec::plain("books and paper", [0.6, 0.5, 0.38]);

/// The bulb's position: on the camera's ray through [`LIGHT_NDC`], [`LIGHT_DEPTH`] ahead.
pub fn light_position() -> DVec3 {
    let forward = (CAMERA.target - CAMERA.position).normalize();
    let right = forward.cross(DVec3::Y).normalize();
    let up = right.cross(forward);
    let tan = (CAMERA.fov_y_degrees.to_radians() * 0.5).tan();
    CAMERA.position
        + (forward + right * (LIGHT_NDC[0] * tan * ASPECT) + up * (LIGHT_NDC[1] * tan))
            * LIGHT_DEPTH
}

fn room(c: &mut Content) {
    let mut floor = Geometry::default();
    floor.cuboid(DVec3::new(-1.6, -0.05, -0.6), DVec3::new(2.0, 0.0, 1.6));
    c.add("floor", FLOOR, floor);
    let mut walls = Geometry::default();
    walls.cuboid(DVec3::new(-1.6, 0.0, -0.6), DVec3::new(2.0, 2.5, -0.45));
    walls.cuboid(DVec3::new(1.6, 0.0, -0.45), DVec3::new(1.75, 2.5, 1.6));
    c.add("walls", WALL, walls);
}

fn desk(c: &mut Content) {
    let mut ply = Geometry::default();
    table(
        &mut ply,
        [0.1, -0.08],
        0.0,
        DVec3::new(1.6, 0.03, 0.74),
        DESK,
        0.04,
    );
    // A wall shelf on two brackets, and a file organiser of five slotted plates.
    shelving(
        &mut ply,
        DVec3::new(-0.7, 1.3, -0.45),
        DVec3::new(0.3, 1.52, -0.27),
        2,
        0.018,
    );
    for i in 0..5 {
        let x = 0.32 + 0.04 * f64::from(i);
        ply.cuboid(
            DVec3::new(x, DESK, -0.36),
            DVec3::new(x + 0.005, DESK + 0.2, -0.12),
        );
    }
    ply.cuboid(
        DVec3::new(0.32, DESK, -0.36),
        DVec3::new(0.485, DESK + 0.01, -0.12),
    );
    c.add("desk, shelf and organiser", BIRCH, ply);
    let mut monitor = Geometry::default();
    monitor.cuboid(
        DVec3::new(-0.45, DESK + 0.1, -0.34),
        DVec3::new(0.1, DESK + 0.42, -0.32),
    );
    monitor.cuboid(
        DVec3::new(-0.2, DESK, -0.36),
        DVec3::new(-0.15, DESK + 0.12, -0.33),
    );
    monitor.cuboid(
        DVec3::new(-0.27, DESK, -0.4),
        DVec3::new(-0.08, DESK + 0.01, -0.28),
    );
    // A mug.
    monitor.cuboid(
        DVec3::new(0.5, DESK, 0.0),
        DVec3::new(0.58, DESK + 0.1, 0.08),
    );
    c.add("monitor and mug", PLASTIC, monitor);
    let mut paper = Geometry::default();
    for (i, (dx, dz)) in [(0.0, 0.0), (0.02, -0.01), (-0.01, 0.015)]
        .into_iter()
        .enumerate()
    {
        let y = DESK + 0.035 * i as f64;
        paper.cuboid(
            DVec3::new(0.05 + dx, y, -0.05 + dz),
            DVec3::new(0.28 + dx, y + 0.035, 0.12 + dz),
        );
    }
    for k in 0..6 {
        let x = -0.68 + 0.035 * f64::from(k);
        let tall = 0.2 + 0.015 * f64::from(k % 3);
        paper.cuboid(
            DVec3::new(x, 1.318, -0.44),
            DVec3::new(x + 0.03, 1.318 + tall, -0.29),
        );
    }
    c.add("books", PAPER, paper);
}

/// The scene.
pub fn scene() -> CorpusScene {
    let mut c = Content::default();
    room(&mut c);
    desk(&mut c);
    c.finish(
        "light_off_screen",
        (
            CAMERA,
            LightSpec::Point {
                position: light_position(),
                aim: DVec3::new(0.0, DESK, -0.3),
                intensity: 0.6,
                color: [1.0, 0.85, 0.65],
            },
        ),
        Vec::new(),
        SceneFileSpec {
            comment: "A desk against a wall at 1 m scale, a bare bulb hanging just beyond \
             the right edge of the view (NDC x 1.12, y 0.45 at 16:9), a monitor, \
             books and a slotted file organiser between it and the wall. The bulb's \
             shadow frustum is widened to 150 degrees so that it takes in the desk, \
             the wall and the floor below the desk. Extinction about 0.3 per metre: \
             optical depth 0.3 across the desk, 1 across the room.",
            medium: MediumSpec {
                rayleigh: [0.01, 0.02, 0.04],
                mie: 0.25,
                mie_absorption: 0.0,
                g: 0.5,
            },
            shadow_size: 2048,
            ambient: 0.02,
            point_shadow_fov_degrees: Some(150.0),
        },
    )
}
