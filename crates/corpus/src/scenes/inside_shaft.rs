//! `inside_shaft`: a 20 m warehouse lit only through a 3 m skylight in its roof; the camera
//! stands in the sun shaft under it, 1.7 m above the floor, and looks across it past racks
//! and crates. Every view ray starts in the lit volume: probes rays whose lit part is at
//! their start, and the sun near the zenith (the epipole far off screen).

use super::{Content, CorpusScene};
use crate::document::{CameraSpec, LightSpec, MaterialSpec};
use crate::geometry::Geometry;
use crate::parts::shelving;
use crate::scene_file::{MediumSpec, SceneFileSpec};
use glam::DVec3;

/// Half the inner width (x) and depth (z), the height and the walls' thickness, metres.
const HALF: [f64; 2] = [10.0, 8.0];
const HEIGHT: f64 = 12.0;
const WALL: f64 = 0.4;
/// Half the skylight's side; the skylight is centred on the roof.
const SKYLIGHT: f64 = 1.5;
/// The direction the sunlight travels.
const SUN: DVec3 = DVec3::new(0.25, -0.95, 0.15);
/// The camera's eye height.
const EYE: f64 = 1.7;

const CONCRETE: MaterialSpec = MaterialSpec::plain("concrete", [0.5, 0.5, 0.48]);
const CLADDING: MaterialSpec = MaterialSpec::plain("wall cladding", [0.62, 0.64, 0.66]);
const STEEL: MaterialSpec = MaterialSpec::plain("rack steel", [0.35, 0.3, 0.25]);
const CARTON: MaterialSpec = MaterialSpec::plain("cartons", [0.62, 0.47, 0.3]);

/// Where the axis of the shaft through the skylight's centre is at the camera's eye height.
pub fn shaft_at_eye() -> DVec3 {
    let sun = SUN.normalize();
    let top = DVec3::new(0.0, HEIGHT, 0.0);
    top + sun * ((HEIGHT - EYE) / -sun.y)
}

fn shell(c: &mut Content) {
    let ([hx, hz], t) = (HALF, WALL);
    let mut floor = Geometry::default();
    floor.cuboid(
        DVec3::new(-hx - t, -0.3, -hz - t),
        DVec3::new(hx + t, 0.0, hz + t),
    );
    c.add("floor slab", CONCRETE, floor);
    let mut walls = Geometry::default();
    walls.cuboid(
        DVec3::new(-hx - t, 0.0, -hz - t),
        DVec3::new(hx + t, HEIGHT, -hz),
    );
    walls.cuboid(
        DVec3::new(-hx - t, 0.0, hz),
        DVec3::new(hx + t, HEIGHT, hz + t),
    );
    walls.cuboid(DVec3::new(-hx - t, 0.0, -hz), DVec3::new(-hx, HEIGHT, hz));
    walls.cuboid(DVec3::new(hx, 0.0, -hz), DVec3::new(hx + t, HEIGHT, hz));
    // The roof around the skylight, its upstand and glazing bars.
    let (s, top) = (SKYLIGHT, HEIGHT + t);
    walls.cuboid(
        DVec3::new(-hx - t, HEIGHT, -hz - t),
        DVec3::new(-s, top, hz + t),
    );
    walls.cuboid(
        DVec3::new(s, HEIGHT, -hz - t),
        DVec3::new(hx + t, top, hz + t),
    );
    walls.cuboid(DVec3::new(-s, HEIGHT, -hz - t), DVec3::new(s, top, -s));
    walls.cuboid(DVec3::new(-s, HEIGHT, s), DVec3::new(s, top, hz + t));
    c.add("walls and roof", CLADDING, walls);
    let mut steel = Geometry::default();
    for k in [-1.0, 1.0] {
        let a = k * s / 3.0;
        steel.cuboid(
            DVec3::new(a - 0.04, HEIGHT, -s),
            DVec3::new(a + 0.04, top, s),
        );
        steel.cuboid(
            DVec3::new(-s, HEIGHT, a - 0.04),
            DVec3::new(s, top, a + 0.04),
        );
    }
    // A roof truss line under the skylight, crossing the shaft.
    steel.cuboid(
        DVec3::new(-hx, HEIGHT - 0.6, 0.8),
        DVec3::new(hx, HEIGHT - 0.3, 0.95),
    );
    for i in 0..4 {
        let x0 = -8.5 + 3.0 * f64::from(i);
        shelving(
            &mut steel,
            DVec3::new(x0, 0.0, -hz + 0.2),
            DVec3::new(x0 + 2.7, 3.2, -hz + 1.3),
            5,
            0.08,
        );
    }
    for i in 0..3 {
        let z0 = -5.0 + 3.0 * f64::from(i);
        shelving(
            &mut steel,
            DVec3::new(-hx + 0.2, 0.0, z0),
            DVec3::new(-hx + 1.3, 3.2, z0 + 2.7),
            5,
            0.08,
        );
    }
    c.add("racks and trusses", STEEL, steel);
}

fn cartons(c: &mut Content) {
    let mut boxes = Geometry::default();
    let stacks: [([f64; 2], u32); 7] = [
        ([-3.5, -2.0], 3),
        ([-1.0, -4.5], 2),
        ([4.0, -3.0], 4),
        ([5.5, 2.5], 1),
        ([-6.0, 3.0], 2),
        ([1.8, 1.2], 1),
        ([6.5, -6.0], 3),
    ];
    for ([x, z], n) in stacks {
        for level in 0..n {
            let y = 0.8 * f64::from(level);
            let shift = 0.06 * f64::from(level % 2);
            boxes.cuboid(
                DVec3::new(x - 0.6 + shift, y, z - 0.5),
                DVec3::new(x + 0.6 + shift, y + 0.8, z + 0.5 - shift),
            );
        }
    }
    // Cartons on the racks' lower shelves.
    for i in 0..4 {
        let x0 = -8.3 + 3.0 * f64::from(i);
        boxes.cuboid(
            DVec3::new(x0, 0.08, -HALF[1] + 0.3),
            DVec3::new(x0 + 1.1, 0.7, -HALF[1] + 1.2),
        );
    }
    c.add("cartons", CARTON, boxes);
}

/// The scene.
pub fn scene() -> CorpusScene {
    let mut c = Content::default();
    shell(&mut c);
    cartons(&mut c);
    let eye = shaft_at_eye();
    c.finish(
        "inside_shaft",
        (
            CameraSpec {
                position: eye,
                target: eye + DVec3::new(-8.0, 2.5, -5.0),
                fov_y_degrees: 65.0,
                near: 0.05,
                far: 80.0,
            },
            LightSpec::Directional {
                direction: SUN,
                irradiance: 10.0,
                color: [1.0, 0.95, 0.88],
            },
        ),
        Vec::new(),
        SceneFileSpec {
            comment: "A 20 m warehouse lit only through a 3 m skylight; the camera stands in \
             the sun shaft under it, 1.7 m above the floor, looking across it past \
             racks and cartons. Extinction about 0.035 per metre: optical depth 0.7 \
             across the warehouse.",
            medium: MediumSpec {
                rayleigh: [0.003, 0.006, 0.012],
                mie: 0.025,
                mie_absorption: 0.0,
                g: 0.7,
            },
            shadow_size: 2048,
            ambient: 0.02,
            point_shadow_fov_degrees: None,
        },
    )
}
