//! A procedural terrain, for outdoor light shafts at kilometre scale: a heightfield over a
//! square, smooth rolling ground plus ridged mountains whose crests shadow the valleys below a
//! low sun. Deterministic: the same parameters give the same mesh, bit for bit.
//!
//! Layout: the square spans x in `center.x +- half_size` and z in `center.z +- half_size`,
//! y up; [`TerrainParams::height_at`] gives the ground's y, always within `center.y +-
//! height`. The features scale with the square: the broadest hills' noise cells are half of
//! `half_size`, the mountains' 0.4 of it, and the mask gathering them into ranges 1.7 times it.

use crate::checker::{num, Checker};
use crate::file::GeneratedDesc;
use crate::limits::MAX_LENGTH;
use crate::mesh::{Instance, Material, Mesh, MeshSet};
use glam::{DMat4, DVec2, DVec3};

/// Most quads a side of the terrain may have.
pub const MAX_RESOLUTION: u32 = 1024;

/// Side of one texture tile on the ground, in metres: texcoords are world (x, z) over it.
pub const TILE_SIZE: f64 = 100.0;

/// Octaves of the rolling ground, each half the size and amplitude of the one before.
const HILL_OCTAVES: u32 = 4;

/// Octaves of the ridged mountains.
const RIDGE_OCTAVES: u32 = 3;

/// Lattice cells of the broadest hill octave per `half_size`.
const HILL_CELLS: f64 = 2.0;

/// Lattice cells of the broadest ridge octave per `half_size`.
const RIDGE_CELLS: f64 = 2.5;

/// Lattice cells of the mask that gathers the ridges into ranges, per `half_size`.
const MASK_CELLS: f64 = 0.6;

/// The terrain's parameters, with the defaults of [`TerrainParams::default`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TerrainParams {
    /// Half the side of the square, in x and z: 12000 m.
    pub half_size: f64,
    /// Centre of the square; its y is the middle of the height range: (0, 0, 0).
    pub center: [f64; 3],
    /// Quads a side, in [1, [`MAX_RESOLUTION`]]: 256.
    pub resolution: u32,
    /// Seed of the noise: 1.
    pub seed: u32,
    /// Peak amplitude: heights lie within `center.y +- height`: 600 m.
    pub height: f64,
    /// Share of the amplitude given to the ridged mountains, in [0, 1] (the rest is rolling
    /// hills): 0.6.
    pub ridges: f64,
    /// Diffuse albedo, RGB in [0, 1]: (0.25, 0.24, 0.2).
    pub albedo: [f64; 3],
}

impl Default for TerrainParams {
    fn default() -> Self {
        TerrainParams {
            half_size: 12000.0,
            center: [0.0; 3],
            resolution: 256,
            seed: 1,
            height: 600.0,
            ridges: 0.6,
            albedo: [0.25, 0.24, 0.2],
        }
    }
}

/// A 32-bit mix of a lattice point, the seed and an octave, as a value in [-1, 1].
fn lattice(i: i64, j: i64, seed: u32, octave: u32) -> f64 {
    let mut h = (i as u32).wrapping_mul(0x8da6_b343)
        ^ (j as u32).wrapping_mul(0xd816_3841)
        ^ seed.wrapping_mul(0xcb1a_b31f)
        ^ octave.wrapping_mul(0x1656_67b1);
    h ^= h >> 16;
    h = h.wrapping_mul(0x7feb_352d);
    h ^= h >> 15;
    h = h.wrapping_mul(0x846c_a68b);
    h ^= h >> 16;
    f64::from(h) / f64::from(u32::MAX) * 2.0 - 1.0
}

/// Smooth value noise in [-1, 1]: the lattice values blended by a quintic fade, so that the
/// surface and its slope are continuous.
fn value_noise(p: DVec2, seed: u32, octave: u32) -> f64 {
    let cell = p.floor();
    let (i, j) = (cell.x as i64, cell.y as i64);
    let fade = |t: f64| t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
    let (u, v) = (fade(p.x - cell.x), fade(p.y - cell.y));
    let lerp = |a: f64, b: f64, t: f64| a + (b - a) * t;
    let near = lerp(
        lattice(i, j, seed, octave),
        lattice(i + 1, j, seed, octave),
        u,
    );
    let far = lerp(
        lattice(i, j + 1, seed, octave),
        lattice(i + 1, j + 1, seed, octave),
        u,
    );
    lerp(near, far, v)
}

/// An offset per octave, so that the octaves' lattices do not line up at the centre.
fn shift(octave: u32) -> DVec2 {
    let k = f64::from(octave);
    DVec2::new(0.37 + 0.618 * k, 0.71 + 0.414 * k)
}

impl TerrainParams {
    /// Triangles the terrain has: two a quad.
    pub fn triangle_count(&self) -> u64 {
        2 * u64::from(self.resolution) * u64::from(self.resolution)
    }

    /// The ground's shape at `p`, the offset from the centre over `half_size`: in [-1, 1].
    /// Rolling hills (fractal value noise, normalised by its amplitudes) plus, weighted by
    /// `ridges`, mountains: ridged noise (1 - |n|)^2, crests where the noise crosses zero,
    /// gathered into ranges by a broad mask, mapped from [0, 1] to [-1, 1].
    pub fn shape(&self, p: DVec2) -> f64 {
        let (mut hills, mut total) = (0.0, 0.0);
        for k in 0..HILL_OCTAVES {
            let (scale, amplitude) = (2f64.powi(k as i32), 0.5f64.powi(k as i32));
            let q = p * HILL_CELLS * scale + shift(k);
            hills += amplitude * value_noise(q, self.seed, k);
            total += amplitude;
        }
        hills /= total;
        let (mut crests, mut total) = (0.0, 0.0);
        for k in 0..RIDGE_OCTAVES {
            let (scale, amplitude) = (2f64.powi(k as i32), 0.5f64.powi(k as i32));
            let q = p * RIDGE_CELLS * scale + shift(k + 8);
            let n = 1.0 - value_noise(q, self.seed, k + 8).abs();
            crests += amplitude * n * n;
            total += amplitude;
        }
        let m = value_noise(p * MASK_CELLS + shift(16), self.seed, 16);
        // 0 over the broad valleys, 1 along the ranges, smoothly between.
        let t = ((m + 0.25) / 0.5).clamp(0.0, 1.0);
        let mask = t * t * (3.0 - 2.0 * t);
        let mountains = crests / total * mask;
        (1.0 - self.ridges) * hills + self.ridges * (2.0 * mountains - 1.0)
    }

    /// The ground's height (world y) at world (x, z), inside the square or beyond it.
    pub fn height_at(&self, x: f64, z: f64) -> f64 {
        let [cx, cy, cz] = self.center;
        let p = DVec2::new(x - cx, z - cz) / self.half_size;
        cy + self.height * self.shape(p)
    }

    /// Unit normal at world (x, z): the central-difference gradient over one quad's width.
    pub fn normal_at(&self, x: f64, z: f64) -> DVec3 {
        let d = 2.0 * self.half_size / f64::from(self.resolution.max(1));
        let dx = (self.height_at(x + d, z) - self.height_at(x - d, z)) / (2.0 * d);
        let dz = (self.height_at(x, z + d) - self.height_at(x, z - d)) / (2.0 * d);
        DVec3::new(-dx, 1.0, -dz).normalize()
    }

    /// The mesh, in the square's own space (origin at `center`), one instance placing it,
    /// casting shadows, with `albedo` as its material.
    pub fn build(&self) -> MeshSet {
        let n = self.resolution;
        let [cx, cy, cz] = self.center;
        let step = 2.0 * self.half_size / f64::from(n);
        let mut mesh = Mesh {
            name: "terrain".into(),
            ..Mesh::default()
        };
        for k in 0..=n {
            for i in 0..=n {
                // The last row and column land exactly on the edge.
                let at = |i: u32| {
                    if i == n {
                        self.half_size
                    } else {
                        -self.half_size + f64::from(i) * step
                    }
                };
                let (x, z) = (cx + at(i), cz + at(k));
                let y = self.height_at(x, z);
                mesh.positions
                    .push([at(i) as f32, (y - cy) as f32, at(k) as f32]);
                mesh.normals.push(self.normal_at(x, z).as_vec3().to_array());
                mesh.texcoords
                    .push([(x / TILE_SIZE) as f32, (z / TILE_SIZE) as f32]);
            }
        }
        let index = |i: u32, k: u32| k * (n + 1) + i;
        for k in 0..n {
            for i in 0..n {
                let (a, b) = (index(i, k), index(i + 1, k));
                let (c, d) = (index(i, k + 1), index(i + 1, k + 1));
                // Counter-clockwise seen from above (+y).
                mesh.indices.extend([a, c, d, a, d, b]);
            }
        }
        let rgb = self.albedo.map(|v| v as f32);
        MeshSet {
            meshes: vec![mesh],
            materials: vec![Material {
                base_color: rgb,
                emissive: [0.0; 3],
                ..Material::default()
            }],
            instances: vec![Instance {
                mesh: 0,
                material: 0,
                world: DMat4::from_translation(DVec3::new(cx, cy, cz)),
                casts_shadows: true,
            }],
            textures: Vec::new(),
        }
    }
}

/// The mesh of a `Terrain` entry, or `None` after reporting its bad parameters.
pub(crate) fn generate(c: &mut Checker, g: &GeneratedDesc) -> Option<MeshSet> {
    let GeneratedDesc::Terrain {
        half_size,
        center,
        resolution,
        seed,
        height,
        ridges,
        albedo,
    } = *g
    else {
        // Not a terrain: `atrium::generate` builds the atrium and sends terrains here.
        return None;
    };
    let d = TerrainParams::default();
    let p = TerrainParams {
        half_size: half_size.unwrap_or(d.half_size),
        center: center.unwrap_or(d.center),
        resolution: resolution.unwrap_or(d.resolution),
        seed: seed.unwrap_or(d.seed),
        height: height.unwrap_or(d.height),
        ridges: ridges.unwrap_or(d.ridges),
        albedo: albedo.unwrap_or(d.albedo),
    };
    let errors = c.errors.len();
    check(c, &p);
    (c.errors.len() == errors).then(|| p.build())
}

/// Reports every parameter outside the terrains that can be built.
fn check(c: &mut Checker, p: &TerrainParams) {
    c.field("half_size", |c| c.length(p.half_size));
    c.field("center", |c| c.point(p.center));
    if !(1..=MAX_RESOLUTION).contains(&p.resolution) {
        c.fail_at(
            &["resolution"],
            format!("{} must be in [1, {MAX_RESOLUTION}]", p.resolution),
        );
    }
    c.field("height", |c| {
        if !(p.height >= 0.0 && p.height <= MAX_LENGTH) {
            c.fail(format!(
                "{} must be a height in [0, {}] m",
                num(p.height),
                num(MAX_LENGTH)
            ));
        }
    });
    if !(0.0..=1.0).contains(&p.ridges) {
        c.fail_at(&["ridges"], format!("{} must be in [0, 1]", num(p.ridges)));
    }
    c.field("albedo", |c| c.albedo(p.albedo));
}
