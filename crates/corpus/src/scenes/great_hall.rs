//! `great_hall`: a 50 m hall, a nave between two rows of piers under clerestory windows
//! (ten a side, each with a mullion and a transom) and three tall lancets in the far wall;
//! the sun, beyond the far wall on the right, enters through the right-hand clerestory and
//! the lancets and crosses the nave between the piers towards the camera.
//! Probes the 50 m scale: long rays, shafts tens of metres long, small features far away.

use super::{Content, CorpusScene};
use crate::document::{CameraSpec, LightSpec, MaterialSpec};
use crate::geometry::Geometry;
use crate::parts::{pierced_wall, window_frame, Opening, Run};
use crate::scene_file::{MediumSpec, SceneFileSpec};
use glam::DVec3;

/// Half the inner width and length, the height and the walls' thickness, metres.
const HALF_WIDTH: f64 = 10.0;
const HALF_LENGTH: f64 = 25.0;
const HEIGHT: f64 = 20.0;
const WALL: f64 = 1.2;
/// The piers' rows stand at x = +-PIER_ROW, every BAY along the hall.
const PIER_ROW: f64 = 5.0;
const BAY: f64 = 5.0;
const PIER_HEIGHT: f64 = 12.0;

const STONE: MaterialSpec = MaterialSpec::plain("limestone", [0.7, 0.66, 0.58]);
const FLAGS: MaterialSpec = MaterialSpec::plain("floor flags", [0.45, 0.43, 0.4]);
const LEAD: MaterialSpec = MaterialSpec::plain("window leads", [0.25, 0.25, 0.27]);
const OAK: MaterialSpec = MaterialSpec::plain("oak", [0.4, 0.27, 0.16]);

/// The clerestory windows of one side wall, centred between the piers.
fn clerestory() -> Vec<Opening> {
    (0..10)
        .map(|k| {
            let z = -HALF_LENGTH + BAY * (f64::from(k) + 0.5);
            Opening {
                along: [z - 1.2, z + 1.2],
                height: [13.0, 18.0],
            }
        })
        .collect()
}

/// The lancets of the far end wall.
fn lancets() -> Vec<Opening> {
    [-4.0, 0.0, 4.0]
        .map(|x| Opening {
            along: [x - 0.8, x + 0.8],
            height: [3.0, 16.0],
        })
        .to_vec()
}

fn shell(c: &mut Content) {
    let (w, l, t) = (HALF_WIDTH, HALF_LENGTH, WALL);
    let mut floor = Geometry::default();
    floor.cuboid(
        DVec3::new(-w - t, -0.5, -l - t),
        DVec3::new(w + t, 0.0, l + t),
    );
    c.add("floor", FLAGS, floor);
    let mut masonry = Geometry::default();
    masonry.cuboid(
        DVec3::new(-w - t, HEIGHT, -l - t),
        DVec3::new(w + t, HEIGHT + 1.0, l + t),
    );
    let windows = clerestory();
    for side in [-1.0, 1.0] {
        let (x0, x1) = if side > 0.0 { (w, w + t) } else { (-w - t, -w) };
        pierced_wall(
            &mut masonry,
            Run::Z,
            DVec3::new(x0, 0.0, -l),
            DVec3::new(x1, HEIGHT, l),
            &windows,
        );
    }
    pierced_wall(
        &mut masonry,
        Run::X,
        DVec3::new(-w - t, 0.0, -l - t),
        DVec3::new(w + t, HEIGHT, -l),
        &lancets(),
    );
    masonry.cuboid(DVec3::new(-w - t, 0.0, l), DVec3::new(w + t, HEIGHT, l + t));
    // Piers with a plinth, and the arcade beam each row carries.
    for x in [-PIER_ROW, PIER_ROW] {
        for k in 1..10 {
            let z = -l + BAY * f64::from(k);
            masonry.cuboid(
                DVec3::new(x - 0.5, 0.0, z - 0.5),
                DVec3::new(x + 0.5, PIER_HEIGHT, z + 0.5),
            );
            masonry.cuboid(
                DVec3::new(x - 0.7, 0.0, z - 0.7),
                DVec3::new(x + 0.7, 0.6, z + 0.7),
            );
        }
        masonry.cuboid(
            DVec3::new(x - 0.6, PIER_HEIGHT, -l),
            DVec3::new(x + 0.6, PIER_HEIGHT + 1.2, l),
        );
    }
    c.add("masonry", STONE, masonry);
    let mut leads = Geometry::default();
    for side in [-1.0, 1.0] {
        let depth = if side > 0.0 { [w, w + t] } else { [-w - t, -w] };
        for o in &windows {
            window_frame(&mut leads, Run::Z, *o, depth, [1, 1], 0.15);
        }
    }
    for o in lancets() {
        window_frame(&mut leads, Run::X, o, [-l - t, -l], [1, 3], 0.12);
    }
    c.add("window tracery", LEAD, leads);
}

fn furnishings(c: &mut Content) {
    let mut pews = Geometry::default();
    for row in 0..12 {
        let z = -14.0 + 2.0 * f64::from(row);
        for (x0, x1) in [(-4.0, -0.8), (0.8, 4.0)] {
            pews.cuboid(DVec3::new(x0, 0.42, z), DVec3::new(x1, 0.47, z + 0.45));
            pews.cuboid(
                DVec3::new(x0, 0.47, z + 0.45),
                DVec3::new(x1, 0.95, z + 0.5),
            );
            for x in [x0, x1 - 0.06] {
                pews.cuboid(DVec3::new(x, 0.0, z), DVec3::new(x + 0.06, 0.95, z + 0.5));
            }
        }
    }
    // A long table on a dais at the far end.
    pews.cuboid(DVec3::new(-5.0, 0.0, -23.5), DVec3::new(5.0, 0.3, -19.0));
    crate::parts::table(
        &mut pews,
        [0.0, -21.0],
        0.3,
        DVec3::new(4.0, 0.08, 1.2),
        0.9,
        0.12,
    );
    c.add("pews and table", OAK, pews);
}

/// The scene.
pub fn scene() -> CorpusScene {
    let mut c = Content::default();
    shell(&mut c);
    furnishings(&mut c);
    c.finish(
        "great_hall",
        (
            CameraSpec {
                position: DVec3::new(-2.0, 1.7, 22.5),
                target: DVec3::new(1.0, 7.0, -20.0),
                fov_y_degrees: 60.0,
                near: 0.2,
                far: 150.0,
            },
            LightSpec::Directional {
                direction: DVec3::new(-0.6, -0.7, 0.35),
                irradiance: 12.0,
                color: [1.0, 0.94, 0.84],
            },
        ),
        Vec::new(),
        SceneFileSpec {
            comment: "A 50 m hall: a nave between two rows of piers under clerestory \
             windows, three tall lancets in the far wall; the sun, beyond the far \
             wall on the right, enters through the right-hand clerestory and the \
             lancets and crosses the nave between the piers. Extinction about 0.012 \
             per metre: optical depth 0.6 along the hall.",
            medium: MediumSpec {
                rayleigh: [0.0015, 0.003, 0.006],
                mie: 0.008,
                mie_absorption: 0.0,
                g: 0.7,
            },
            shadow_size: 2048,
            ambient: 0.02,
            point_shadow_fov_degrees: None,
        },
    )
}
