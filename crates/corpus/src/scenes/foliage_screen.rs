//! `foliage_screen`: a 2 m garden trellis hung with two panels of leaves and a potted shrub of
//! crossed leaf quads, every leaf cut out of its quad by a base-colour texture's alpha (alpha
//! mode MASK); the low sun behind the screen shines through the holes towards the camera.
//! Probes cut-out shadow casters (many small irregular holes) with the epipole on screen.

use super::{Content, CorpusScene};
use crate::document::{CameraSpec, LightSpec, MaterialSpec};
use crate::geometry::Geometry;
use crate::scene_file::{MediumSpec, SceneFileSpec};
use crate::texture::{foliage_rgba, png};
use crate::CorpusError;
use glam::DVec3;

/// Texels a side of each foliage texture, leaves in it, and the alpha below which a texel is
/// a hole.
const TEXTURE_SIZE: u32 = 256;
const LEAVES: u32 = 80;
const CUTOFF: f64 = 0.5;

const GRAVEL: MaterialSpec = MaterialSpec::plain("gravel", [0.5, 0.48, 0.44]);
const WOOD: MaterialSpec = MaterialSpec::plain("trellis wood", [0.45, 0.32, 0.2]);
const POT: MaterialSpec = MaterialSpec::plain("terracotta", [0.6, 0.3, 0.2]);

const fn leaves(name: &'static str, base_color: [f64; 3], texture: usize) -> MaterialSpec {
    MaterialSpec {
        name,
        base_color,
        texture: Some(texture),
        alpha_cutoff: Some(CUTOFF),
    }
}

fn trellis(c: &mut Content) {
    let mut ground = Geometry::default();
    ground.cuboid(DVec3::new(-3.0, -0.1, -4.0), DVec3::new(3.0, 0.0, 4.0));
    c.add("ground", GRAVEL, ground);
    let mut wood = Geometry::default();
    for x in [-1.0, 1.0] {
        wood.cuboid(
            DVec3::new(x - 0.035, 0.0, -0.035),
            DVec3::new(x + 0.035, 2.1, 0.035),
        );
    }
    for (y0, y1) in [(2.0, 2.07), (0.08, 0.14), (1.05, 1.09)] {
        wood.cuboid(DVec3::new(-1.06, y0, -0.06), DVec3::new(1.06, y1, -0.025));
    }
    c.add("trellis", WOOD, wood);
    let mut back = Geometry::default();
    back.quad(
        DVec3::new(-0.96, 0.14, -0.045),
        DVec3::new(1.92, 0.0, 0.0),
        DVec3::new(0.0, 1.86, 0.0),
    );
    c.add(
        "foliage panel, back",
        leaves("leaves A", [0.32, 0.5, 0.2], 0),
        back,
    );
    let mut front = Geometry::default();
    front.quad(
        DVec3::new(-0.9, 0.25, 0.04),
        DVec3::new(1.75, 0.0, 0.0),
        DVec3::new(0.0, 1.7, 0.0),
    );
    c.add(
        "foliage panel, front",
        leaves("leaves B", [0.28, 0.46, 0.18], 1),
        front,
    );
}

fn shrub(c: &mut Content) {
    let (x, z) = (0.75, 0.9);
    let mut pot = Geometry::default();
    pot.cuboid(
        DVec3::new(x - 0.18, 0.0, z - 0.18),
        DVec3::new(x + 0.18, 0.35, z + 0.18),
    );
    c.add("pot", POT, pot);
    let mut crossed = Geometry::default();
    for k in 0..3 {
        let a = std::f64::consts::PI * f64::from(k) / 3.0;
        let half = DVec3::new(a.cos(), 0.0, a.sin()) * 0.4;
        crossed.quad(
            DVec3::new(x, 0.3, z) - half,
            half * 2.0,
            DVec3::new(0.0, 0.85, 0.0),
        );
    }
    c.add("shrub", leaves("leaves A", [0.32, 0.5, 0.2], 0), crossed);
}

/// The scene; an error if a texture cannot be encoded.
pub fn scene() -> Result<CorpusScene, CorpusError> {
    let texture = |seed| {
        png(&foliage_rgba(TEXTURE_SIZE, LEAVES, seed), TEXTURE_SIZE).map_err(|e| {
            CorpusError::Texture {
                scene: "foliage_screen",
                message: e.to_string(),
            }
        })
    };
    let textures = vec![texture(11)?, texture(23)?];
    let mut c = Content::default();
    trellis(&mut c);
    shrub(&mut c);
    Ok(c.finish(
        "foliage_screen",
        (
            CameraSpec {
                position: DVec3::new(0.5, 1.1, 2.8),
                target: DVec3::new(-0.1, 1.2, 0.0),
                fov_y_degrees: 60.0,
                near: 0.02,
                far: 10.0,
            },
            LightSpec::Directional {
                direction: DVec3::new(0.15, -0.42, 0.89),
                irradiance: 4.0,
                color: [1.0, 0.9, 0.75],
            },
        ),
        textures,
        SceneFileSpec {
            comment: "A 2 m garden trellis hung with two panels of leaves and a potted \
             shrub, each leaf cut out of its quad by the base-colour texture's \
             alpha (alpha mode MASK, cutoff 0.5); the low sun behind the screen \
             shines through the holes towards the camera. Extinction about 0.09 per \
             metre: optical depth 0.2 across the garden, 0.9 to the far plane.",
            medium: MediumSpec {
                rayleigh: [0.005, 0.01, 0.02],
                mie: 0.07,
                mie_absorption: 0.005,
                g: 0.45,
            },
            shadow_size: 2048,
            ambient: 0.03,
            point_shadow_fov_degrees: None,
        },
    ))
}
