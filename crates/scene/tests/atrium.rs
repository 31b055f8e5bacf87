//! The procedural atrium: its triangle count is the parameters' formula, its bounds are as
//! designed, every triangle faces the way its normals say, the openings are open, and two
//! builds are equal; the shipped scene generates it.

mod mesh_support;

use epigraph_scene::atrium::{AtriumParams, FLOOR_THICKNESS};
use epigraph_scene::mesh::MeshSet;
use epigraph_scene::{load, parse};
use glam::DVec3;
use mesh_support::mesh_hit;
use std::path::{Path, PathBuf};

/// Counted here from the parts, independently of the library's formula: a box floor; per
/// wall per bay two faces of (s + 9) and a reveal of (s + 3) quads, plus 4 rim quads; a
/// capped cylinder of 4 m triangles; 12 a bar.
fn expected_triangles(p: &AtriumParams) -> u64 {
    let s = u64::from(p.arch_segments);
    let bays = u64::from(p.rows) * u64::from(p.openings);
    let wall = bays * (2 * (s + 9) + 2 * (s + 3)) + 4 * 2;
    let [cx, cy, cz] = p.lattice_cells.map(u64::from);
    let bars = cx * (cy + 1) * (cz + 1) + (cx + 1) * cy * (cz + 1) + (cx + 1) * (cy + 1) * cz;
    let columns = u64::from(p.columns[0]) * u64::from(p.columns[1]);
    12 + 4 * wall + columns * 4 * u64::from(p.column_segments) + 12 * bars
}

fn small() -> AtriumParams {
    AtriumParams {
        half_size: [6.0, 4.0],
        height: 5.0,
        rows: 1,
        openings: 3,
        arch_segments: 6,
        columns: [2, 3],
        column_segments: 8,
        column_height: 3.0,
        lattice_cells: [3, 1, 2],
        lattice_heights: [3.5, 4.5],
        ..AtriumParams::default()
    }
}

#[test]
fn triangle_count_is_the_parameters_formula() {
    for p in [AtriumParams::default(), small()] {
        let set = p.build();
        assert_eq!(set.triangle_count() as u64, expected_triangles(&p), "{p:?}");
        assert_eq!(p.triangle_count(), expected_triangles(&p));
    }
    // On the order of 100k by default.
    let n = AtriumParams::default().build().triangle_count();
    assert!((50_000..200_000).contains(&n), "{n}");
}

#[test]
fn bounds_are_as_designed() {
    for p in [AtriumParams::default(), small()] {
        let (lo, hi) = p.build().bounds().expect("instances");
        let [hx, hz] = p.half_size;
        let t = p.wall_thickness;
        let want_lo = DVec3::new(-(hx + t), -FLOOR_THICKNESS, -(hz + t));
        let want_hi = DVec3::new(hx + t, p.height, hz + t);
        assert!((lo - want_lo).abs().max_element() < 1e-5, "{lo} {want_lo}");
        assert!((hi - want_hi).abs().max_element() < 1e-5, "{hi} {want_hi}");
        assert_eq!(p.bounds(), (want_lo, want_hi));
    }
}

#[test]
fn normals_are_unit_indices_in_range_and_triangles_face_their_normals() {
    let set = small().build();
    for m in &set.meshes {
        assert_eq!(m.normals.len(), m.positions.len(), "{}", m.name);
        for n in &m.normals {
            let len = glam::Vec3::from(*n).length();
            assert!((len - 1.0).abs() < 1e-5, "{}: {n:?}", m.name);
        }
        assert!(
            m.indices.iter().all(|&i| (i as usize) < m.positions.len()),
            "{}",
            m.name
        );
        for t in m.indices.chunks_exact(3) {
            let p = |k: usize| glam::Vec3::from(m.positions[t[k] as usize]);
            let face = (p(1) - p(0)).cross(p(2) - p(0));
            let n: glam::Vec3 = t
                .iter()
                .map(|&i| glam::Vec3::from(m.normals[i as usize]))
                .sum();
            assert!(
                face.dot(n) > 0.0,
                "{}: triangle {t:?} faces away from its normals",
                m.name
            );
        }
    }
}

#[test]
fn two_builds_are_equal() {
    assert_eq!(
        AtriumParams::default().build(),
        AtriumParams::default().build()
    );
    assert_ne!(AtriumParams::default().build(), small().build());
}

/// Distance along a ray to the nearest triangle of the instances of mesh `mesh`.
fn hit(set: &MeshSet, mesh: usize, origin: DVec3, dir: DVec3) -> Option<f64> {
    let only = MeshSet {
        instances: set
            .instances
            .iter()
            .filter(|i| i.mesh == mesh)
            .copied()
            .collect(),
        ..set.clone()
    };
    mesh_hit(&only, origin, dir)
}

#[test]
fn openings_are_open_and_piers_are_solid() {
    let p = small();
    let set = p.build();
    let [hx, hz] = p.half_size;
    let t = p.wall_thickness;
    let length = 2.0 * (hx + t);
    let bay = length / f64::from(p.openings);
    let y = p.height / f64::from(p.rows) / 2.0;
    for i in 0..p.openings {
        let x = -length / 2.0 + (f64::from(i) + 0.5) * bay;
        // Mesh 1 is the wall along x, placed at z = +-(hz + t / 2).
        assert_eq!(
            hit(&set, 1, DVec3::new(x, y, 0.0), DVec3::Z),
            None,
            "opening {i}"
        );
        let pier = hit(&set, 1, DVec3::new(x + bay / 2.0, y, 0.0), DVec3::Z);
        assert!(
            pier.is_some_and(|d| (d - hz).abs() < 1e-4),
            "pier {i}: {pier:?}"
        );
    }
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

#[test]
fn the_shipped_atrium_scene_generates_the_default_atrium_inside_its_shadow_box() {
    let s = load(&root().join("graphs/scenes/atrium.ron")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.meshes, AtriumParams::default().build());
    assert!(s.primitives.is_empty());
    assert_eq!(s.raster_meshes(), s.meshes);
    let (lo, hi) = s.meshes.bounds().expect("meshes");
    let epigraph_scene::light::LightKind::Directional {
        shadow_center,
        shadow_extent,
        ..
    } = s.light.kind
    else {
        panic!("a sun")
    };
    // Every corner of the bounds lies inside the shadow box, whatever the direction.
    let far_corner = (lo - shadow_center).abs().max((hi - shadow_center).abs());
    assert!(
        far_corner.length() <= shadow_extent,
        "{far_corner} {shadow_extent}"
    );
}

#[test]
fn bad_parameters_are_errors_at_their_field() {
    let scene = std::fs::read_to_string(root().join("graphs/scenes/atrium.ron")).expect("scene");
    let bad = scene.replace(
        "Atrium()",
        "Atrium(\n        arch_segments: 7,\n        rows: 0,\n    )",
    );
    let e = parse(Path::new("a.ron"), &bad)
        .expect_err("bad atrium")
        .to_string();
    let line = bad
        .lines()
        .position(|l| l.contains("arch_segments"))
        .expect("line")
        + 1;
    assert!(
        e.contains(&format!(
            "a.ron:{line}:24: generated[0].arch_segments: 7 must be even"
        )),
        "{e}"
    );
    assert!(
        e.contains(&format!(
            "a.ron:{}:15: generated[0].rows: 0 must be at least 1",
            line + 1
        )),
        "{e}"
    );
    let wide = scene.replace("Atrium()", "Atrium(rows: 6, opening_width: 0.95)");
    let e = parse(Path::new("a.ron"), &wide)
        .expect_err("arches too wide")
        .to_string();
    assert!(
        e.contains("generated[0].opening_width: an arch of radius"),
        "{e}"
    );
}
