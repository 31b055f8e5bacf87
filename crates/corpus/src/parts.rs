//! Building blocks the corpus scenes share: walls pierced by rectangular openings, window
//! frames with mullions, and furniture-like boxes (tables, shelves, crates).

use crate::geometry::Geometry;
use glam::DVec3;

/// A rectangular opening in a wall: from `along[0]` to `along[1]` along the wall and from
/// `height[0]` to `height[1]` up, in world coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Opening {
    /// Extent along the wall.
    pub along: [f64; 2],
    /// Extent up.
    pub height: [f64; 2],
}

/// Which horizontal axis a wall runs along.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Run {
    /// Along x; its thickness is in z.
    X,
    /// Along z; its thickness is in x.
    Z,
}

/// A wall filling the box `lo`..`hi` but for `openings` (which must not overlap): cut into
/// vertical strips at the openings' edges, each strip solid where no opening covers it.
pub fn pierced_wall(g: &mut Geometry, run: Run, lo: DVec3, hi: DVec3, openings: &[Opening]) {
    let axis = match run {
        Run::X => 0,
        Run::Z => 2,
    };
    let mut cuts = vec![lo[axis], hi[axis]];
    for o in openings {
        cuts.extend(o.along);
    }
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    for pair in cuts.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let middle = (a + b) * 0.5;
        let mut holes: Vec<[f64; 2]> = openings
            .iter()
            .filter(|o| o.along[0] < middle && middle < o.along[1])
            .map(|o| o.height)
            .collect();
        holes.sort_by(|p, q| p[0].total_cmp(&q[0]));
        let mut y = lo.y;
        for hole in holes.iter().chain(std::iter::once(&[hi.y, hi.y])) {
            if hole[0] > y {
                let (mut s, mut e) = (lo, hi);
                s[axis] = a;
                e[axis] = b;
                s.y = y;
                e.y = hole[0];
                g.cuboid(s, e);
            }
            y = y.max(hole[1]);
        }
    }
}

/// A frame inside `opening` of a wall whose thickness spans `depth` (world z for a wall
/// running along x, x for one along z): a border of `bar` all round, `columns` vertical
/// mullions and `rows` transoms evenly between, each `bar` wide and half the wall deep.
pub fn window_frame(
    g: &mut Geometry,
    run: Run,
    opening: Opening,
    depth: [f64; 2],
    [columns, rows]: [u32; 2],
    bar: f64,
) {
    let middle = (depth[0] + depth[1]) * 0.5;
    let half = (depth[1] - depth[0]) * 0.25;
    let [a0, a1] = opening.along;
    let [y0, y1] = opening.height;
    let place = |g: &mut Geometry, along: [f64; 2], up: [f64; 2]| {
        let (lo, hi) = match run {
            Run::X => (
                DVec3::new(along[0], up[0], middle - half),
                DVec3::new(along[1], up[1], middle + half),
            ),
            Run::Z => (
                DVec3::new(middle - half, up[0], along[0]),
                DVec3::new(middle + half, up[1], along[1]),
            ),
        };
        g.cuboid(lo, hi);
    };
    place(g, [a0, a1], [y0, y0 + bar]);
    place(g, [a0, a1], [y1 - bar, y1]);
    place(g, [a0, a0 + bar], [y0 + bar, y1 - bar]);
    place(g, [a1 - bar, a1], [y0 + bar, y1 - bar]);
    for i in 1..=columns {
        let c = a0 + (a1 - a0) * f64::from(i) / f64::from(columns + 1);
        place(g, [c - bar * 0.5, c + bar * 0.5], [y0 + bar, y1 - bar]);
    }
    for j in 1..=rows {
        let c = y0 + (y1 - y0) * f64::from(j) / f64::from(rows + 1);
        place(g, [a0 + bar, a1 - bar], [c - bar * 0.5, c + bar * 0.5]);
    }
}

/// A table standing on `floor` (its y) centred at `center` (x, z): a top of `size` (x, y
/// thickness, z) at `height` and four legs of side `leg` set in from its corners.
pub fn table(g: &mut Geometry, center: [f64; 2], floor: f64, size: DVec3, height: f64, leg: f64) {
    let [cx, cz] = center;
    let top = DVec3::new(cx, floor + height - size.y * 0.5, cz);
    g.cuboid(top - size * 0.5, top + size * 0.5);
    for (sx, sz) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        let x = cx + sx * (size.x * 0.5 - leg);
        let z = cz + sz * (size.z * 0.5 - leg);
        g.cuboid(
            DVec3::new(x - leg * 0.5, floor, z - leg * 0.5),
            DVec3::new(x + leg * 0.5, floor + height - size.y, z + leg * 0.5),
        );
    }
}

/// Open shelving from `lo` to `hi`: two end panels of `panel` thickness and `shelves`
/// boards evenly up, the lowest on the floor.
pub fn shelving(g: &mut Geometry, lo: DVec3, hi: DVec3, shelves: u32, panel: f64) {
    let run_x = hi.x - lo.x >= hi.z - lo.z;
    let mut end = |at_lo: bool| {
        let (mut s, mut e) = (lo, hi);
        match (run_x, at_lo) {
            (true, true) => e.x = lo.x + panel,
            (true, false) => s.x = hi.x - panel,
            (false, true) => e.z = lo.z + panel,
            (false, false) => s.z = hi.z - panel,
        }
        g.cuboid(s, e);
    };
    end(true);
    end(false);
    for i in 0..shelves {
        let y = lo.y + (hi.y - lo.y - panel) * f64::from(i) / f64::from(shelves.max(2) - 1);
        g.cuboid(DVec3::new(lo.x, y, lo.z), DVec3::new(hi.x, y + panel, hi.z));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pierced_wall_leaves_its_openings_empty() {
        let mut g = Geometry::default();
        let hole = Opening {
            along: [1.0, 2.0],
            height: [1.0, 2.0],
        };
        pierced_wall(
            &mut g,
            Run::X,
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(3.0, 3.0, 0.2),
            &[hole],
        );
        // Left strip, right strip, and below and above the hole: four boxes.
        assert_eq!(g.triangle_count(), 4 * 12);
        let inside = g
            .positions
            .iter()
            .any(|p| p[0] > 1.0 && p[0] < 2.0 && p[1] > 1.0 && p[1] < 2.0);
        assert!(!inside);
    }
}
