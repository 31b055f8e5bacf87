//! One atrium wall: a slab with rows of round-arched openings through it, as flat-shaded
//! triangles. Local frame: the wall runs along X centred on 0, stands on y = 0, and its two
//! faces lie at z = +-thickness / 2.

use crate::mesh::Mesh;
use crate::tessellate::Builder;
use glam::{DVec2, DVec3};
use std::f64::consts::PI;

/// Fraction of a bay's height below an opening (the sill) and above its arch's apex.
pub const SILL: f64 = 0.15;

/// A wall's shape.
#[derive(Debug, Clone, Copy)]
pub struct WallShape {
    /// Length along X.
    pub length: f64,
    /// Height.
    pub height: f64,
    /// Thickness along Z.
    pub thickness: f64,
    /// Rows of openings.
    pub rows: u32,
    /// Openings a row.
    pub openings: u32,
    /// Opening width over bay width.
    pub opening_width: f64,
    /// Segments of each arch (even).
    pub arch_segments: u32,
}

/// Triangles of one wall: per bay two faces of `s + 9` and a reveal of `2 s + 6`, plus 8 for
/// the top, bottom and ends.
pub fn wall_triangles(rows: u128, openings: u128, segments: u128) -> u128 {
    rows * openings * (4 * segments + 24) + 8
}

/// Adds triangles, each flipped where needed so that it faces `n`.
struct Faces {
    b: Builder,
}

impl Faces {
    fn triangle(&mut self, p: [DVec3; 3], n: [DVec3; 3]) {
        let v: Vec<u32> = p.iter().zip(n).map(|(&p, n)| self.b.vertex(p, n)).collect();
        let facing = (p[1] - p[0]).cross(p[2] - p[0]).dot(n[0] + n[1] + n[2]);
        if facing >= 0.0 {
            self.b.triangle(v[0], v[1], v[2]);
        } else {
            self.b.triangle(v[0], v[2], v[1]);
        }
    }

    /// A quad a, b, c, d (in order around it) facing `n`.
    fn quad(&mut self, p: [DVec3; 4], n: [DVec3; 4]) {
        self.triangle([p[0], p[1], p[2]], [n[0], n[1], n[2]]);
        self.triangle([p[0], p[2], p[3]], [n[0], n[2], n[3]]);
    }

    /// A triangle of the face plane, on both faces.
    fn face(&mut self, t: f64, p: [DVec2; 3]) {
        for side in [1.0, -1.0] {
            let n = DVec3::Z * side;
            self.triangle(p.map(|q| q.extend(side * t / 2.0)), [n; 3]);
        }
    }

    /// A quad of the face plane, on both faces.
    fn face_quad(&mut self, t: f64, lo: DVec2, hi: DVec2) {
        self.face(t, [lo, DVec2::new(hi.x, lo.y), hi]);
        self.face(t, [lo, hi, DVec2::new(lo.x, hi.y)]);
    }

    /// The quad through the wall's thickness along the edge a-b, facing `na` at a and `nb`
    /// at b.
    fn through(&mut self, t: f64, a: DVec2, b: DVec2, na: DVec3, nb: DVec3) {
        let (front, back) = (t / 2.0, -t / 2.0);
        self.quad(
            [
                a.extend(back),
                b.extend(back),
                b.extend(front),
                a.extend(front),
            ],
            [na, nb, nb, na],
        );
    }
}

/// The wall's mesh.
pub fn wall(w: &WallShape, name: &str) -> Mesh {
    let mut f = Faces {
        b: Builder::default(),
    };
    let t = w.thickness;
    let bay = DVec2::new(
        w.length / f64::from(w.openings),
        w.height / f64::from(w.rows),
    );
    for row in 0..w.rows {
        for col in 0..w.openings {
            let lo =
                DVec2::new(-w.length / 2.0, 0.0) + bay * DVec2::new(f64::from(col), f64::from(row));
            opening_bay(&mut f, w, lo, bay);
        }
    }
    let (x, h) = (w.length / 2.0, w.height);
    let corner = |u: f64, v: f64| DVec2::new(u, v);
    f.through(t, corner(-x, h), corner(x, h), DVec3::Y, DVec3::Y);
    f.through(
        t,
        corner(-x, 0.0),
        corner(x, 0.0),
        DVec3::NEG_Y,
        DVec3::NEG_Y,
    );
    f.through(
        t,
        corner(-x, 0.0),
        corner(-x, h),
        DVec3::NEG_X,
        DVec3::NEG_X,
    );
    f.through(t, corner(x, 0.0), corner(x, h), DVec3::X, DVec3::X);
    f.b.done(name)
}

/// One bay from `lo` of size `bay`: its faces around the opening, and the opening's reveal.
fn opening_bay(f: &mut Faces, w: &WallShape, lo: DVec2, bay: DVec2) {
    let t = w.thickness;
    let hi = lo + bay;
    let r = w.opening_width * bay.x / 2.0;
    let center_x = lo.x + bay.x / 2.0;
    let sill = lo.y + SILL * bay.y;
    let spring = hi.y - SILL * bay.y - r;
    let (x0, x1) = (center_x - r, center_x + r);
    let arch_center = DVec2::new(center_x, spring);
    let s = w.arch_segments;
    // Arch points from the right spring (k = 0) over the apex (s / 2) to the left (s).
    let arch: Vec<DVec2> = (0..=s)
        .map(|k| arch_center + DVec2::from_angle(PI * f64::from(k) / f64::from(s)) * r)
        .collect();
    f.face_quad(t, lo, DVec2::new(hi.x, sill));
    f.face_quad(t, DVec2::new(lo.x, sill), DVec2::new(x0, spring));
    f.face_quad(t, DVec2::new(x1, sill), DVec2::new(hi.x, spring));
    let (top_right, top_left) = (hi, DVec2::new(lo.x, hi.y));
    f.face(t, [DVec2::new(hi.x, spring), top_right, arch[0]]);
    for k in 0..s as usize {
        let corner = if k < s as usize / 2 {
            top_right
        } else {
            top_left
        };
        f.face(t, [arch[k], corner, arch[k + 1]]);
    }
    f.face(t, [arch[s as usize / 2], top_right, top_left]);
    f.face(t, [arch[s as usize], top_left, DVec2::new(lo.x, spring)]);
    // The reveal faces into the opening.
    let (a, b) = (DVec2::new(x0, sill), DVec2::new(x1, sill));
    f.through(t, a, b, DVec3::Y, DVec3::Y);
    f.through(t, a, arch[s as usize], DVec3::X, DVec3::X);
    f.through(t, b, arch[0], DVec3::NEG_X, DVec3::NEG_X);
    let inward = |p: DVec2| (arch_center - p).normalize().extend(0.0);
    for k in 0..s as usize {
        f.through(
            t,
            arch[k],
            arch[k + 1],
            inward(arch[k]),
            inward(arch[k + 1]),
        );
    }
}
