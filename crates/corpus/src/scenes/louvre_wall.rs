//! `louvre_wall`: a covered terrace closed on one side by a 10 m louvred wall, 36 slats 12 mm
//! thick tilted across the light of a spot lamp behind it, so each gap passes a thin shaft.
//! Probes the min/max trees and the refinement on many thin, closely spaced shadow edges.

use super::{Content, CorpusScene};
use crate::document::{CameraSpec, LightSpec, MaterialSpec};
use crate::geometry::Geometry;
use crate::scene_file::{MediumSpec, SceneFileSpec};
use glam::{DMat4, DVec3};

/// Slats in the wall, the lowest and highest slat's centre heights, and their tilt about the
/// wall's axis (degrees, the inner edge down).
const SLATS: u32 = 36;
const SLAT_SPAN: [f64; 2] = [0.4, 3.7];
const TILT_DEGREES: f64 = 40.0;
/// Half the wall's length and its height, metres.
const HALF_LENGTH: f64 = 5.0;
const HEIGHT: f64 = 4.0;

const STONE: MaterialSpec = MaterialSpec::plain("paving", [0.55, 0.53, 0.5]);
const TIMBER: MaterialSpec = MaterialSpec::plain("cedar", [0.55, 0.4, 0.28]);
const RENDER: MaterialSpec = MaterialSpec::plain("render", [0.78, 0.76, 0.72]);
const STEEL: MaterialSpec = MaterialSpec::plain("dark steel", [0.2, 0.2, 0.21]);

fn louvre(c: &mut Content) {
    let mut slats = Geometry::default();
    for i in 0..SLATS {
        let y = SLAT_SPAN[0] + (SLAT_SPAN[1] - SLAT_SPAN[0]) * f64::from(i) / f64::from(SLATS - 1);
        let world = DMat4::from_translation(DVec3::new(0.0, y, 0.0))
            * DMat4::from_rotation_x(TILT_DEGREES.to_radians());
        slats.oriented_box(world, DVec3::new(HALF_LENGTH, 0.006, 0.045));
    }
    c.add("louvre slats", TIMBER, slats);
    let mut frame = Geometry::default();
    for k in -2..=2 {
        let x = f64::from(k) * HALF_LENGTH / 2.0;
        frame.cuboid(
            DVec3::new(x - 0.075, 0.0, -0.1),
            DVec3::new(x + 0.075, HEIGHT, 0.1),
        );
    }
    let l = HALF_LENGTH + 0.075;
    frame.cuboid(
        DVec3::new(-l, HEIGHT - 0.2, -0.12),
        DVec3::new(l, HEIGHT, 0.12),
    );
    frame.cuboid(DVec3::new(-l, 0.0, -0.12), DVec3::new(l, 0.25, 0.12));
    c.add("louvre frame", STEEL, frame);
}

fn terrace(c: &mut Content) {
    let mut paving = Geometry::default();
    paving.cuboid(DVec3::new(-8.0, -0.2, -10.0), DVec3::new(8.0, 0.0, 10.0));
    c.add("paving", STONE, paving);
    let mut building = Geometry::default();
    // The roof over the terrace and the side wall it rests on.
    building.cuboid(
        DVec3::new(-6.25, HEIGHT, -0.3),
        DVec3::new(6.0, HEIGHT + 0.25, 8.0),
    );
    building.cuboid(DVec3::new(-6.25, 0.0, -0.3), DVec3::new(-6.0, HEIGHT, 8.0));
    building.cuboid(
        DVec3::new(-6.0, 0.0, -0.12),
        DVec3::new(-(HALF_LENGTH + 0.075), HEIGHT, 0.12),
    );
    c.add("roof and side wall", RENDER, building);
    let mut furniture = Geometry::default();
    // Two benches along the light, a planter box and a long table.
    for x in [-3.5, 0.5] {
        furniture.cuboid(DVec3::new(x, 0.4, 2.0), DVec3::new(x + 2.2, 0.46, 2.45));
        for end in [x + 0.1, x + 2.05] {
            furniture.cuboid(DVec3::new(end, 0.0, 2.05), DVec3::new(end + 0.05, 0.4, 2.4));
        }
    }
    furniture.cuboid(DVec3::new(-5.8, 0.0, 4.0), DVec3::new(-4.8, 0.7, 7.0));
    crate::parts::table(
        &mut furniture,
        [-1.0, 4.6],
        0.0,
        DVec3::new(3.0, 0.05, 0.9),
        0.74,
        0.06,
    );
    c.add("terrace furniture", TIMBER, furniture);
}

/// The scene.
pub fn scene() -> CorpusScene {
    let mut c = Content::default();
    louvre(&mut c);
    terrace(&mut c);
    c.finish(
        "louvre_wall",
        (
            CameraSpec {
                position: DVec3::new(4.2, 1.5, 7.5),
                target: DVec3::new(-1.5, 1.6, 0.0),
                fov_y_degrees: 60.0,
                near: 0.1,
                far: 60.0,
            },
            LightSpec::Spot {
                position: DVec3::new(1.5, 7.0, -7.0),
                aim: DVec3::new(-0.5, 0.0, 5.0),
                intensity: 1500.0,
                cone_half_angle_degrees: 32.0,
                color: [1.0, 0.95, 0.85],
            },
        ),
        Vec::new(),
        SceneFileSpec {
            comment: "A covered terrace closed by a 10 m louvred wall: 36 slats 12 mm thick, \
             tilted 40 degrees across the light of a spot lamp behind the wall, \
             each gap passing a thin shaft. Extinction about 0.04 per metre: \
             optical depth 0.4 across the terrace.",
            medium: MediumSpec {
                rayleigh: [0.004, 0.008, 0.016],
                mie: 0.03,
                mie_absorption: 0.0,
                g: 0.7,
            },
            shadow_size: 2048,
            ambient: 0.02,
            point_shadow_fov_degrees: None,
        },
    )
}
