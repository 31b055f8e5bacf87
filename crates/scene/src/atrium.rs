//! A procedural atrium, for light shafts through many occluders without shipping a large
//! file: a floor, four walls pierced by rows of round-arched openings, a grid of columns, and
//! a lattice of thin bars hanging above them. Deterministic: the same parameters give the
//! same meshes, bit for bit.
//!
//! Layout: the court spans x in [-half_size.x, half_size.x] and z in [-half_size.y,
//! half_size.y] inside walls of `wall_thickness`, on a floor whose top is y = 0; the bounds
//! are x in +-(half_size.x + wall_thickness), z likewise, y from -[`FLOOR_THICKNESS`] to
//! `height`.

use crate::atrium_wall::{wall, wall_triangles, WallShape, SILL};
use crate::checker::{num, Checker};
use crate::file::GeneratedDesc;
use crate::mesh::{Instance, Material, Mesh, MeshSet};
use crate::tessellate::{cuboid, cylinder};
use glam::{DMat4, DVec3};
use std::f64::consts::{FRAC_PI_2, PI};

/// Thickness of the floor slab below y = 0, in metres.
pub const FLOOR_THICKNESS: f64 = 0.25;

/// Most triangles an atrium may have, so that a typo cannot exhaust memory.
pub const MAX_TRIANGLES: u64 = 20_000_000;

/// Fraction of the court's half size the lattice spans.
pub const LATTICE_SPAN: f64 = 0.8;

/// The atrium's parameters, with the defaults of [`AtriumParams::default`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtriumParams {
    /// Half width (x) and half depth (z) of the court inside the walls: (14, 14) m.
    pub half_size: [f64; 2],
    /// Wall height: 12 m.
    pub height: f64,
    /// Wall thickness: 0.8 m.
    pub wall_thickness: f64,
    /// Rows of openings up each wall: 3.
    pub rows: u32,
    /// Openings a row on each wall: 8.
    pub openings: u32,
    /// Opening width over bay width, in (0, 1): 0.5.
    pub opening_width: f64,
    /// Segments of each semicircular arch, even: 32.
    pub arch_segments: u32,
    /// Columns across (x) and deep (z), evenly over the court: (8, 8).
    pub columns: [u32; 2],
    /// Column radius: 0.35 m.
    pub column_radius: f64,
    /// Column height: 7 m.
    pub column_height: f64,
    /// Segments around a column: 48.
    pub column_segments: u32,
    /// Lattice cells across (x), up (y) and deep (z): (24, 2, 24).
    pub lattice_cells: [u32; 3],
    /// Heights of the lattice's lowest and highest bars: (8, 10) m.
    pub lattice_heights: [f64; 2],
    /// Side of a lattice bar's square section: 0.06 m.
    pub bar_width: f64,
}

impl Default for AtriumParams {
    fn default() -> Self {
        AtriumParams {
            half_size: [14.0, 14.0],
            height: 12.0,
            wall_thickness: 0.8,
            rows: 3,
            openings: 8,
            opening_width: 0.5,
            arch_segments: 32,
            columns: [8, 8],
            column_radius: 0.35,
            column_height: 7.0,
            column_segments: 48,
            lattice_cells: [24, 2, 24],
            lattice_heights: [8.0, 10.0],
            bar_width: 0.06,
        }
    }
}

/// Bars of a lattice of `cells`: along x, y and z between neighbouring nodes.
pub fn lattice_bars([x, y, z]: [u32; 3]) -> u128 {
    let (x, y, z) = (u128::from(x), u128::from(y), u128::from(z));
    x * (y + 1) * (z + 1) + (x + 1) * y * (z + 1) + (x + 1) * (y + 1) * z
}

impl AtriumParams {
    /// Triangles the atrium has: a 12-triangle floor, four walls ([`wall_triangles`]),
    /// 4 x segments a column, 12 a lattice bar (saturating at `u64::MAX`).
    pub fn triangle_count(&self) -> u64 {
        let walls = wall_triangles(
            self.rows.into(),
            self.openings.into(),
            self.arch_segments.into(),
        );
        let columns = u128::from(self.columns[0]) * u128::from(self.columns[1]);
        let total = 12
            + 4 * walls
            + columns * 4 * u128::from(self.column_segments)
            + 12 * lattice_bars(self.lattice_cells);
        u64::try_from(total).unwrap_or(u64::MAX)
    }

    /// World bounds (min, max) as designed.
    pub fn bounds(&self) -> (DVec3, DVec3) {
        let [hx, hz] = self.half_size;
        let t = self.wall_thickness;
        (
            DVec3::new(-(hx + t), -FLOOR_THICKNESS, -(hz + t)),
            DVec3::new(hx + t, self.height, hz + t),
        )
    }

    /// Each wall's shape: along x (north and south, covering the corners), along z.
    fn walls(&self) -> [WallShape; 2] {
        let [hx, hz] = self.half_size;
        let shape = |length| WallShape {
            length,
            height: self.height,
            thickness: self.wall_thickness,
            rows: self.rows,
            openings: self.openings,
            opening_width: self.opening_width,
            arch_segments: self.arch_segments,
        };
        [shape(2.0 * (hx + self.wall_thickness)), shape(2.0 * hz)]
    }

    /// The meshes: floor, two wall shapes, a column and the lattice, with four materials.
    pub fn build(&self) -> MeshSet {
        let [hx, hz] = self.half_size;
        let t = self.wall_thickness;
        let mut set = MeshSet::default();
        for rgb in [
            [0.55, 0.52, 0.48],
            [0.72, 0.68, 0.6],
            [0.7, 0.68, 0.62],
            [0.25, 0.22, 0.2],
        ] {
            set.materials.push(Material {
                base_color: rgb,
                emissive: [0.0; 3],
                ..Material::default()
            });
        }
        let place = |set: &mut MeshSet, mesh: usize, material: usize, world: DMat4| {
            set.instances.push(Instance {
                mesh,
                material,
                world,
                casts_shadows: true,
            });
        };
        let mut floor = cuboid(
            DVec3::new(0.0, -FLOOR_THICKNESS / 2.0, 0.0),
            DVec3::new(hx + t, FLOOR_THICKNESS / 2.0, hz + t),
        );
        floor.name = "atrium floor".into();
        set.meshes.push(floor);
        place(&mut set, 0, 0, DMat4::IDENTITY);
        let [along_x, along_z] = self.walls();
        set.meshes.push(wall(&along_x, "atrium wall x"));
        set.meshes.push(wall(&along_z, "atrium wall z"));
        for side in [1.0, -1.0] {
            let turn = if side > 0.0 { 0.0 } else { PI };
            let z = DMat4::from_translation(DVec3::new(0.0, 0.0, side * (hz + t / 2.0)));
            place(&mut set, 1, 1, z * DMat4::from_rotation_y(turn));
            let x = DMat4::from_translation(DVec3::new(side * (hx + t / 2.0), 0.0, 0.0));
            place(&mut set, 2, 1, x * DMat4::from_rotation_y(side * FRAC_PI_2));
        }
        let h = self.column_height / 2.0;
        let mut column = cylinder(DVec3::ZERO, self.column_radius, h, self.column_segments);
        column.name = "atrium column".into();
        set.meshes.push(column);
        let [cx, cz] = self.columns;
        for i in 0..cx {
            for k in 0..cz {
                let x = -hx + (f64::from(i) + 0.5) * 2.0 * hx / f64::from(cx);
                let z = -hz + (f64::from(k) + 0.5) * 2.0 * hz / f64::from(cz);
                place(&mut set, 3, 2, DMat4::from_translation(DVec3::new(x, h, z)));
            }
        }
        set.meshes.push(self.lattice());
        place(&mut set, 4, 3, DMat4::IDENTITY);
        set
    }

    /// Every lattice bar, a box from node to node lengthened by half a bar width at each end
    /// so that joints close.
    fn lattice(&self) -> Mesh {
        let [hx, hz] = self.half_size;
        let lo = DVec3::new(
            -LATTICE_SPAN * hx,
            self.lattice_heights[0],
            -LATTICE_SPAN * hz,
        );
        let hi = DVec3::new(
            LATTICE_SPAN * hx,
            self.lattice_heights[1],
            LATTICE_SPAN * hz,
        );
        let cells = self.lattice_cells.map(f64::from);
        let step = (hi - lo) / DVec3::from_array(cells);
        let node = |i: u32, j: u32, k: u32| lo + step * DVec3::new(i.into(), j.into(), k.into());
        let [nx, ny, nz] = self.lattice_cells;
        let mut mesh = Mesh {
            name: "atrium lattice".into(),
            ..Mesh::default()
        };
        let half = DVec3::splat(self.bar_width / 2.0);
        for i in 0..=nx {
            for j in 0..=ny {
                for k in 0..=nz {
                    let a = node(i, j, k);
                    let ends = [
                        (i < nx).then(|| node(i + 1, j, k)),
                        (j < ny).then(|| node(i, j + 1, k)),
                        (k < nz).then(|| node(i, j, k + 1)),
                    ];
                    for b in ends.into_iter().flatten() {
                        append(&mut mesh, cuboid((a + b) / 2.0, (b - a).abs() / 2.0 + half));
                    }
                }
            }
        }
        mesh
    }
}

/// Adds `part`'s vertices and triangles to `mesh`.
fn append(mesh: &mut Mesh, part: Mesh) {
    let base = mesh.positions.len() as u32;
    mesh.positions.extend(part.positions);
    mesh.normals.extend(part.normals);
    mesh.indices
        .extend(part.indices.into_iter().map(|i| i + base));
}

/// The meshes of a `generated` entry, or `None` after reporting its bad parameters (a
/// terrain's by [`crate::terrain`]).
pub(crate) fn generate(c: &mut Checker, g: &GeneratedDesc) -> Option<MeshSet> {
    let GeneratedDesc::Atrium {
        half_size,
        height,
        wall_thickness,
        rows,
        openings,
        opening_width,
        arch_segments,
        columns,
        column_radius,
        column_height,
        column_segments,
        lattice_cells,
        lattice_heights,
        bar_width,
    } = *g
    else {
        return crate::terrain::generate(c, g);
    };
    let d = AtriumParams::default();
    let p = AtriumParams {
        half_size: half_size.unwrap_or(d.half_size),
        height: height.unwrap_or(d.height),
        wall_thickness: wall_thickness.unwrap_or(d.wall_thickness),
        rows: rows.unwrap_or(d.rows),
        openings: openings.unwrap_or(d.openings),
        opening_width: opening_width.unwrap_or(d.opening_width),
        arch_segments: arch_segments.unwrap_or(d.arch_segments),
        columns: columns.unwrap_or(d.columns),
        column_radius: column_radius.unwrap_or(d.column_radius),
        column_height: column_height.unwrap_or(d.column_height),
        column_segments: column_segments.unwrap_or(d.column_segments),
        lattice_cells: lattice_cells.unwrap_or(d.lattice_cells),
        lattice_heights: lattice_heights.unwrap_or(d.lattice_heights),
        bar_width: bar_width.unwrap_or(d.bar_width),
    };
    let errors = c.errors.len();
    check(c, &p);
    (c.errors.len() == errors).then(|| p.build())
}

/// Reports every parameter outside the shapes the atrium can build.
fn check(c: &mut Checker, p: &AtriumParams) {
    c.field("half_size", |c| c.lengths(&p.half_size));
    for (name, v) in [
        ("height", p.height),
        ("wall_thickness", p.wall_thickness),
        ("column_radius", p.column_radius),
        ("column_height", p.column_height),
        ("bar_width", p.bar_width),
    ] {
        c.field(name, |c| c.length(v));
    }
    c.field("lattice_heights", |c| c.lengths(&p.lattice_heights));
    for (name, v, least) in [
        ("rows", p.rows, 1),
        ("openings", p.openings, 1),
        ("column_segments", p.column_segments, 3),
        ("arch_segments", p.arch_segments, 2),
    ] {
        if v < least {
            c.fail_at(&[name], format!("{v} must be at least {least}"));
        }
    }
    if !p.arch_segments.is_multiple_of(2) {
        c.fail_at(
            &["arch_segments"],
            format!("{} must be even (an apex vertex)", p.arch_segments),
        );
    }
    if p.columns.contains(&0) || p.lattice_cells.contains(&0) {
        c.fail("columns and lattice_cells must each be at least 1");
    }
    if !(p.opening_width > 0.0 && p.opening_width < 1.0) {
        c.fail_at(
            &["opening_width"],
            format!("{} must be in (0, 1)", num(p.opening_width)),
        );
    }
    if !c.errors.is_empty() {
        return;
    }
    shape_fits(c, p);
}

/// The parts fit together: arches below the bay tops, columns apart, the lattice and the
/// columns under the walls' height.
fn shape_fits(c: &mut Checker, p: &AtriumParams) {
    let bay_height = p.height / f64::from(p.rows);
    let [along_x, along_z] = p.walls();
    let widest = along_x.length.max(along_z.length) / f64::from(p.openings);
    if p.opening_width * widest / 2.0 >= (1.0 - 2.0 * SILL) * bay_height {
        c.fail_at(
            &["opening_width"],
            format!(
                "an arch of radius {} m does not fit a bay {} m high (at most {} of it)",
                num(p.opening_width * widest / 2.0),
                num(bay_height),
                1.0 - 2.0 * SILL
            ),
        );
    }
    let spacing = (2.0 * p.half_size[0] / f64::from(p.columns[0]))
        .min(2.0 * p.half_size[1] / f64::from(p.columns[1]));
    if 2.0 * p.column_radius >= spacing {
        c.fail_at(
            &["column_radius"],
            format!(
                "columns {} m apart cannot be {} m wide",
                num(spacing),
                num(2.0 * p.column_radius)
            ),
        );
    }
    if p.column_height > p.height {
        c.fail_at(&["column_height"], "columns must not rise above the walls");
    }
    let [lo, hi] = p.lattice_heights;
    if !(lo <= hi && hi + p.bar_width / 2.0 <= p.height) {
        c.fail_at(
            &["lattice_heights"],
            format!(
                "the lattice needs lowest <= highest and its top bars below the walls' {} m",
                num(p.height)
            ),
        );
    }
    let cell = (2.0 * LATTICE_SPAN * p.half_size[0] / f64::from(p.lattice_cells[0]))
        .min(2.0 * LATTICE_SPAN * p.half_size[1] / f64::from(p.lattice_cells[2]));
    if p.bar_width >= cell {
        c.fail_at(
            &["bar_width"],
            format!(
                "bars as wide as the {} m cells close the lattice",
                num(cell)
            ),
        );
    }
    if p.triangle_count() > MAX_TRIANGLES {
        c.fail(format!(
            "{} triangles, more than the {MAX_TRIANGLES} an atrium may have",
            p.triangle_count()
        ));
    }
}
