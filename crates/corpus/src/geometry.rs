//! Triangle geometry in world space, built from boxes and quads: positions, normals, texture
//! coordinates (each face spans [0, 1]^2) and counter-clockwise triangles seen from outside.

use glam::{DMat4, DVec3};

/// Indexed triangles with one normal and one texture coordinate per vertex.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Geometry {
    /// Vertex positions in metres.
    pub positions: Vec<[f32; 3]>,
    /// Unit normals, one per position.
    pub normals: Vec<[f32; 3]>,
    /// Texture coordinates, one per position.
    pub uvs: Vec<[f32; 2]>,
    /// Three indices a triangle.
    pub indices: Vec<u32>,
}

fn f32s(v: DVec3) -> [f32; 3] {
    v.as_vec3().to_array()
}

impl Geometry {
    /// Triangles held.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// A parallelogram from `corner` along `u` and `v`, facing `u x v`; texture coordinates
    /// (0, 0) at `corner`, (1, 0) at `corner + u`, (1, 1) at `corner + u + v`.
    pub fn quad(&mut self, corner: DVec3, u: DVec3, v: DVec3) -> &mut Self {
        let normal = f32s(u.cross(v).normalize());
        let first = self.positions.len() as u32;
        let corners = [
            (corner, [0.0, 0.0]),
            (corner + u, [1.0, 0.0]),
            (corner + u + v, [1.0, 1.0]),
            (corner + v, [0.0, 1.0]),
        ];
        for (p, uv) in corners {
            self.positions.push(f32s(p));
            self.normals.push(normal);
            self.uvs.push(uv);
        }
        self.indices
            .extend([0, 1, 2, 0, 2, 3].into_iter().map(|i| first + i));
        self
    }

    /// An axis-aligned box from `lo` to `hi` (any order per axis): six faces, 12 triangles.
    pub fn cuboid(&mut self, lo: DVec3, hi: DVec3) -> &mut Self {
        let center = (lo + hi) * 0.5;
        let half = (hi - lo).abs() * 0.5;
        self.oriented_box(DMat4::from_translation(center), half)
    }

    /// A box of half extents `half` placed by the rigid transform `world` (its centre at the
    /// local origin).
    pub fn oriented_box(&mut self, world: DMat4, half: DVec3) -> &mut Self {
        let axes = [DVec3::X, DVec3::Y, DVec3::Z];
        for a in 0..3 {
            let (b, c) = ((a + 1) % 3, (a + 2) % 3);
            let (eb, ec) = (axes[b] * 2.0 * half[b], axes[c] * 2.0 * half[c]);
            for sign in [1.0, -1.0] {
                let corner = axes[a] * sign * half[a] - eb * 0.5 - ec * 0.5;
                // e_b x e_c = e_a: swapping the edges turns the face to -e_a.
                let (u, v) = if sign > 0.0 { (eb, ec) } else { (ec, eb) };
                let w = |p: DVec3| world.transform_vector3(p);
                self.quad(world.transform_point3(corner), w(u), w(v));
            }
        }
        self
    }

    /// A box between two points `from` and `to` (its axis), `width` across horizontally and
    /// `depth` across the third way, the width's direction horizontal unless the axis is
    /// vertical.
    pub fn beam(&mut self, from: DVec3, to: DVec3, width: f64, depth: f64) -> &mut Self {
        let axis = (to - from).normalize();
        let side = if axis.y.abs() > 0.99 {
            DVec3::X
        } else {
            axis.cross(DVec3::Y).normalize()
        };
        let third = side.cross(axis);
        let world = DMat4::from_cols(
            side.extend(0.0),
            axis.extend(0.0),
            third.extend(0.0),
            ((from + to) * 0.5).extend(1.0),
        );
        let half = DVec3::new(width, (to - from).length(), depth) * 0.5;
        self.oriented_box(world, half)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faces_point_outwards_and_wind_counter_clockwise() {
        let mut g = Geometry::default();
        g.cuboid(DVec3::new(-1.0, 0.0, 2.0), DVec3::new(1.0, 3.0, 1.0));
        assert_eq!(g.triangle_count(), 12);
        let center = DVec3::new(0.0, 1.5, 1.5);
        for t in g.indices.chunks(3) {
            let p: [DVec3; 3] =
                std::array::from_fn(|k| DVec3::from(g.positions[t[k] as usize].map(f64::from)));
            let n = (p[1] - p[0]).cross(p[2] - p[0]).normalize();
            let stored = DVec3::from(g.normals[t[0] as usize].map(f64::from));
            assert!((n - stored).length() < 1e-6, "{n} vs {stored}");
            assert!(n.dot((p[0] + p[1] + p[2]) / 3.0 - center) > 0.0);
        }
        let (lo, hi) = g
            .positions
            .iter()
            .fold(([f32::MAX; 3], [f32::MIN; 3]), |(lo, hi), p| {
                (
                    std::array::from_fn(|k| lo[k].min(p[k])),
                    std::array::from_fn(|k| hi[k].max(p[k])),
                )
            });
        assert_eq!((lo, hi), ([-1.0, 0.0, 1.0], [1.0, 3.0, 2.0]));
    }

    #[test]
    fn a_beam_spans_its_two_points() {
        let mut g = Geometry::default();
        let (from, to) = (DVec3::new(0.0, 1.0, 0.0), DVec3::new(3.0, 1.0, 4.0));
        g.beam(from, to, 0.2, 0.1);
        let along = (to - from).normalize();
        let reach = g
            .positions
            .iter()
            .map(|p| (DVec3::from(p.map(f64::from)) - from).dot(along))
            .fold(f64::MIN, f64::max);
        assert!((reach - 5.0).abs() < 1e-5, "{reach}");
    }
}
