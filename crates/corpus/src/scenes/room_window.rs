//! `room_window`: a 5 m room, its right wall pierced by a window of two mullions and a
//! transom, the sun high behind the camera shining through it onto the floor and a table.
//! The shafts' vanishing point (the epipole) lies far below the screen, so the epipolar slices
//! are nearly parallel.

use super::{Content, CorpusScene};
use crate::document::{CameraSpec, LightSpec, MaterialSpec};
use crate::geometry::Geometry;
use crate::parts::{pierced_wall, shelving, table, window_frame, Opening, Run};
use crate::scene_file::{MediumSpec, SceneFileSpec};
use glam::DVec3;

/// Half the room's inner width and depth, its height and its walls' thickness, in metres.
const HALF: f64 = 2.5;
const HEIGHT: f64 = 2.8;
const WALL: f64 = 0.2;

const PLASTER: MaterialSpec = MaterialSpec::plain("plaster", [0.75, 0.72, 0.66]);
const CEILING: MaterialSpec = MaterialSpec::plain("ceiling", [0.8, 0.8, 0.78]);
const FLOORING: MaterialSpec = MaterialSpec::plain("oak floor", [0.45, 0.33, 0.22]);
const PAINT: MaterialSpec = MaterialSpec::plain("white paint", [0.88, 0.88, 0.86]);
const WOOD: MaterialSpec = MaterialSpec::plain("walnut", [0.42, 0.28, 0.17]);
const BOOKS: MaterialSpec = MaterialSpec::plain("book covers", [0.5, 0.22, 0.16]);

/// The window in the right wall (x = 2.5 .. 2.7).
const WINDOW: Opening = Opening {
    along: [-0.6, 1.4],
    height: [0.9, 2.4],
};

fn shell(c: &mut Content) {
    let (h, t) = (HALF, WALL);
    let mut floor = Geometry::default();
    floor.cuboid(
        DVec3::new(-h - t, -t, -h - t),
        DVec3::new(h + t, 0.0, h + t),
    );
    c.add("floor", FLOORING, floor);
    let mut ceiling = Geometry::default();
    ceiling.cuboid(
        DVec3::new(-h - t, HEIGHT, -h - t),
        DVec3::new(h + t, HEIGHT + t, h + t),
    );
    c.add("ceiling", CEILING, ceiling);
    let mut walls = Geometry::default();
    walls.cuboid(DVec3::new(-h - t, 0.0, h), DVec3::new(h + t, HEIGHT, h + t));
    walls.cuboid(
        DVec3::new(-h - t, 0.0, -h - t),
        DVec3::new(h + t, HEIGHT, -h),
    );
    walls.cuboid(DVec3::new(-h - t, 0.0, -h), DVec3::new(-h, HEIGHT, h));
    pierced_wall(
        &mut walls,
        Run::Z,
        DVec3::new(h, 0.0, -h),
        DVec3::new(h + t, HEIGHT, h),
        &[WINDOW],
    );
    c.add("walls", PLASTER, walls);
    let mut joinery = Geometry::default();
    window_frame(&mut joinery, Run::Z, WINDOW, [h, h + t], [2, 1], 0.06);
    // The sill inside, and a door panel and skirting on the wall the camera faces.
    joinery.cuboid(DVec3::new(h - 0.12, 0.86, -0.7), DVec3::new(h, 0.9, 1.5));
    joinery.cuboid(DVec3::new(-1.6, 0.0, -h), DVec3::new(-0.7, 2.05, -h + 0.04));
    joinery.cuboid(DVec3::new(-h, 0.0, -h), DVec3::new(h, 0.1, -h + 0.015));
    c.add("window and door joinery", PAINT, joinery);
}

fn furniture(c: &mut Content) {
    let mut wood = Geometry::default();
    table(
        &mut wood,
        [0.9, -1.0],
        0.0,
        DVec3::new(1.4, 0.04, 0.8),
        0.75,
        0.05,
    );
    // A chair: seat on four legs, a back of three slats.
    table(
        &mut wood,
        [0.3, -0.3],
        0.0,
        DVec3::new(0.44, 0.04, 0.44),
        0.46,
        0.04,
    );
    for i in 0..3 {
        let x = 0.14 + 0.16 * f64::from(i);
        wood.cuboid(
            DVec3::new(x - 0.02, 0.46, -0.1),
            DVec3::new(x + 0.02, 0.95, -0.08),
        );
    }
    wood.cuboid(DVec3::new(0.1, 0.95, -0.11), DVec3::new(0.5, 1.0, -0.07));
    shelving(
        &mut wood,
        DVec3::new(-HALF, 0.0, -1.6),
        DVec3::new(-HALF + 0.35, 2.0, 0.2),
        5,
        0.03,
    );
    // A low cabinet against the far wall.
    wood.cuboid(DVec3::new(1.0, 0.0, -2.5), DVec3::new(2.2, 0.85, -2.05));
    c.add("furniture", WOOD, wood);
    let mut books = Geometry::default();
    for shelf in 0..4 {
        let y = 0.03 + f64::from(shelf) * (2.0 - 0.03) / 4.0;
        for k in 0..7 {
            let z0 = -1.5 + 0.22 * f64::from(k) + 0.03 * f64::from((k * 5 + shelf) % 3);
            let tall = 0.2 + 0.04 * f64::from((k + shelf) % 4);
            books.cuboid(
                DVec3::new(-HALF + 0.03, y, z0),
                DVec3::new(-HALF + 0.27, y + tall, z0 + 0.16),
            );
        }
    }
    c.add("books", BOOKS, books);
}

/// The scene.
pub fn scene() -> CorpusScene {
    let mut c = Content::default();
    shell(&mut c);
    furniture(&mut c);
    c.finish(
        "room_window",
        (
            CameraSpec {
                position: DVec3::new(-0.6, 1.55, 2.1),
                target: DVec3::new(0.3, 0.9, -2.5),
                fov_y_degrees: 60.0,
                near: 0.05,
                far: 50.0,
            },
            LightSpec::Directional {
                direction: DVec3::new(-0.5, -0.75, -0.43),
                irradiance: 12.0,
                color: [1.0, 0.92, 0.8],
            },
        ),
        Vec::new(),
        SceneFileSpec {
            comment: "A 5 m room lit by the sun through a window of two mullions and a \
             transom in its right wall; the sun stands high behind the camera, so \
             the shafts' vanishing point (the epipole) lies far below the screen \
             and the epipolar slices run nearly parallel. Extinction about 0.1 per \
             metre: optical depth 0.5 across the room.",
            medium: MediumSpec {
                rayleigh: [0.002, 0.003, 0.005],
                mie: 0.1,
                mie_absorption: 0.0,
                g: 0.5,
            },
            shadow_size: 2048,
            ambient: 0.03,
            point_shadow_fov_degrees: None,
        },
    )
}
