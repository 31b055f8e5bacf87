//! The analytic primitives as triangle meshes, so a rasteriser can draw any scene: boxes with
//! flat faces, UV spheres, capped cylinders, and planes as a square large enough to cover
//! everything the camera and the light can see.

use crate::mesh::{Instance, Material, Mesh, MeshSet};
use crate::primitive::Shape;
use crate::Scene;
use glam::{DMat4, DVec3};
use std::f64::consts::TAU;

/// Segments around a sphere or a cylinder (and half as many rings on a sphere): the chord
/// of a 64-gon leaves 0.12% of the radius uncovered, under a pixel for the shipped scenes.
pub const ROUND_SEGMENTS: u32 = 64;

/// How far a plane's square reaches from the camera, in multiples of the far plane.
const PLANE_REACH: f64 = 4.0;

impl Scene {
    /// Every primitive as a mesh in world space (one instance each, identity transform,
    /// casting shadows), with its albedo as the material.
    pub fn tessellated(&self) -> MeshSet {
        let mut set = MeshSet::default();
        for (i, p) in self.primitives.iter().enumerate() {
            let mesh = match p.shape {
                Shape::Plane { normal, offset } => {
                    let eye = self.camera.position;
                    let center = eye - normal * (normal.dot(eye) - offset);
                    plane(normal, center, PLANE_REACH * self.camera.far)
                }
                Shape::Box { center, half_size } => cuboid(center, half_size),
                Shape::Sphere { center, radius } => sphere(center, radius, ROUND_SEGMENTS),
                Shape::Cylinder {
                    center,
                    radius,
                    half_height,
                } => cylinder(center, radius, half_height, ROUND_SEGMENTS),
            };
            set.meshes.push(mesh);
            set.materials.push(Material {
                base_color: p.albedo.as_vec3().to_array(),
                emissive: [0.0; 3],
                ..Material::default()
            });
            set.instances.push(Instance {
                mesh: i,
                material: i,
                world: DMat4::IDENTITY,
                casts_shadows: true,
            });
        }
        set
    }
}

/// Accumulates vertices and counter-clockwise triangles.
#[derive(Default)]
pub(crate) struct Builder {
    mesh: Mesh,
}

impl Builder {
    pub fn vertex(&mut self, p: DVec3, n: DVec3) -> u32 {
        self.mesh.positions.push(p.as_vec3().to_array());
        self.mesh.normals.push(n.normalize().as_vec3().to_array());
        self.mesh.positions.len() as u32 - 1
    }

    pub fn triangle(&mut self, a: u32, b: u32, c: u32) {
        self.mesh.indices.extend_from_slice(&[a, b, c]);
    }

    /// A quad a, b, c, d counter-clockwise.
    pub fn quad(&mut self, a: u32, b: u32, c: u32, d: u32) {
        self.triangle(a, b, c);
        self.triangle(a, c, d);
    }

    pub fn done(mut self, name: &str) -> Mesh {
        self.mesh.name = name.to_owned();
        self.mesh
    }
}

/// Two unit vectors completing `n` to a right-handed basis (t x b = n).
fn tangents(n: DVec3) -> (DVec3, DVec3) {
    let helper = if n.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
    let t = helper.cross(n).normalize();
    (t, n.cross(t))
}

fn plane(n: DVec3, center: DVec3, half: f64) -> Mesh {
    let (t, b) = tangents(n);
    let mut m = Builder::default();
    let corner = |m: &mut Builder, s: f64, u: f64| m.vertex(center + (t * s + b * u) * half, n);
    let v = [
        corner(&mut m, -1.0, -1.0),
        corner(&mut m, 1.0, -1.0),
        corner(&mut m, 1.0, 1.0),
        corner(&mut m, -1.0, 1.0),
    ];
    m.quad(v[0], v[1], v[2], v[3]);
    m.done("plane")
}

pub(crate) fn cuboid(center: DVec3, half: DVec3) -> Mesh {
    let mut m = Builder::default();
    for n in [
        DVec3::X,
        DVec3::NEG_X,
        DVec3::Y,
        DVec3::NEG_Y,
        DVec3::Z,
        DVec3::NEG_Z,
    ] {
        let (t, b) = tangents(n);
        let face = center + n * half;
        let v: Vec<u32> = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
            .iter()
            .map(|&(s, u)| m.vertex(face + (t * s + b * u) * half, n))
            .collect();
        m.quad(v[0], v[1], v[2], v[3]);
    }
    m.done("box")
}

fn sphere(center: DVec3, radius: f64, segments: u32) -> Mesh {
    let rings = segments / 2;
    let mut m = Builder::default();
    for ring in 0..=rings {
        let polar = std::f64::consts::PI * f64::from(ring) / f64::from(rings);
        for s in 0..=segments {
            let azimuth = TAU * f64::from(s) / f64::from(segments);
            let n = DVec3::new(
                polar.sin() * azimuth.cos(),
                polar.cos(),
                -polar.sin() * azimuth.sin(),
            );
            m.vertex(center + n * radius, n);
        }
    }
    let row = segments + 1;
    for ring in 0..rings {
        for s in 0..segments {
            let a = ring * row + s;
            let (b, c, d) = (a + row, a + row + 1, a + 1);
            m.quad(a, b, c, d);
        }
    }
    m.done("sphere")
}

pub(crate) fn cylinder(center: DVec3, radius: f64, half_height: f64, segments: u32) -> Mesh {
    let mut m = Builder::default();
    let around = |s: u32| {
        let a = TAU * f64::from(s) / f64::from(segments);
        DVec3::new(a.cos(), 0.0, -a.sin())
    };
    let (top, bottom) = (DVec3::Y * half_height, DVec3::NEG_Y * half_height);
    for s in 0..segments {
        let (n0, n1) = (around(s), around(s + 1));
        let a = m.vertex(center + bottom + n0 * radius, n0);
        let b = m.vertex(center + bottom + n1 * radius, n1);
        let c = m.vertex(center + top + n1 * radius, n1);
        let d = m.vertex(center + top + n0 * radius, n0);
        m.quad(a, b, c, d);
    }
    for (cap, n) in [(top, DVec3::Y), (bottom, DVec3::NEG_Y)] {
        let hub = m.vertex(center + cap, n);
        for s in 0..segments {
            let a = m.vertex(center + cap + around(s) * radius, n);
            let b = m.vertex(center + cap + around(s + 1) * radius, n);
            // Counter-clockwise seen from outside: around(s) turns counter-clockwise seen
            // from +Y.
            if n.y > 0.0 {
                m.triangle(hub, a, b);
            } else {
                m.triangle(hub, b, a);
            }
        }
    }
    m.done("cylinder")
}
