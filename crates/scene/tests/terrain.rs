//! The procedural terrain: two triangles a quad, the square's bounds, heights within the
//! amplitude and equal to the height function, unit upward normals, determinism by seed,
//! errors at their field; and the shipped valley scenes generate it with their cameras above
//! the ground.

use epigraph_scene::light::LightKind;
use epigraph_scene::primitive::Shape;
use epigraph_scene::terrain::{TerrainParams, TILE_SIZE};
use epigraph_scene::{load, parse};
use glam::{DVec3, Vec3};
use std::path::{Path, PathBuf};

fn small() -> TerrainParams {
    TerrainParams {
        half_size: 500.0,
        center: [100.0, -20.0, -300.0],
        resolution: 24,
        seed: 7,
        height: 80.0,
        ridges: 0.3,
        albedo: [0.5, 0.4, 0.3],
    }
}

/// The scenes' terrain, as `graphs/scenes/valley.ron` writes it.
fn valley() -> TerrainParams {
    TerrainParams {
        center: [0.0, 600.0, 0.0],
        resolution: 192,
        ..TerrainParams::default()
    }
}

/// Every vertex of `p`'s mesh in world space.
fn world_vertices(p: &TerrainParams) -> Vec<DVec3> {
    let set = p.build();
    assert_eq!(set.instances.len(), 1);
    let world = set.instances[0].world;
    set.meshes[0]
        .positions
        .iter()
        .map(|q| world.transform_point3(DVec3::from(q.map(f64::from))))
        .collect()
}

#[test]
fn triangle_count_is_twice_the_resolution_squared() {
    for resolution in [1, 2, 7, 24, 256] {
        let p = TerrainParams {
            resolution,
            ..small()
        };
        let set = p.build();
        let n = u64::from(resolution);
        assert_eq!(set.triangle_count() as u64, 2 * n * n, "{resolution}");
        assert_eq!(p.triangle_count(), 2 * n * n);
        assert_eq!(set.meshes[0].positions.len() as u64, (n + 1) * (n + 1));
    }
    assert_eq!(TerrainParams::default().build().triangle_count(), 131_072);
}

#[test]
fn bounds_are_the_square_and_heights_lie_within_the_amplitude() {
    for p in [TerrainParams::default(), small(), valley()] {
        let (lo, hi) = p.build().bounds().expect("an instance");
        let [cx, cy, cz] = p.center;
        let h = p.half_size;
        let tolerance = 1e-6 * (h + cx.abs().max(cz.abs()));
        for (got, want) in [
            (lo.x, cx - h),
            (hi.x, cx + h),
            (lo.z, cz - h),
            (hi.z, cz + h),
        ] {
            assert!((got - want).abs() <= tolerance, "{p:?}: {got} {want}");
        }
        // Heights are the height function's, within centre +- height, and use much of it:
        // the ridges rise well above the valleys.
        for v in world_vertices(&p) {
            let want = p.height_at(v.x, v.z);
            assert!(want.is_finite());
            assert!(
                (v.y - want).abs() <= 1e-4 * (p.height + cy.abs()),
                "{v} {want}"
            );
        }
        assert!(
            lo.y >= cy - p.height && hi.y <= cy + p.height,
            "{p:?}: {lo} {hi}"
        );
        assert!(hi.y - lo.y > p.height, "{p:?}: a relief of {}", hi.y - lo.y);
    }
    // The shipped valley spans 125 m to 958 m of its 0 to 1200.
    let (lo, hi) = valley().build().bounds().expect("an instance");
    assert!(
        (lo.y - 125.0).abs() < 1.0 && (hi.y - 958.0).abs() < 1.0,
        "{lo} {hi}"
    );
}

#[test]
fn normals_are_unit_and_upward_and_triangles_face_up() {
    for p in [small(), valley()] {
        let set = p.build();
        let m = &set.meshes[0];
        assert_eq!(m.normals.len(), m.positions.len());
        assert_eq!(m.texcoords.len(), m.positions.len());
        for n in &m.normals {
            let n = Vec3::from(*n);
            assert!((n.length() - 1.0).abs() < 1e-5 && n.y > 0.0, "{n}");
        }
        for t in m.indices.chunks_exact(3) {
            let q = |k: usize| Vec3::from(m.positions[t[k] as usize]);
            assert!((q(1) - q(0)).cross(q(2) - q(0)).y > 0.0, "{t:?}");
        }
        // Texcoords are the world (x, z) over the tile.
        let world = world_vertices(&p);
        for (uv, v) in m.texcoords.iter().zip(&world) {
            let want = [v.x / TILE_SIZE, v.z / TILE_SIZE];
            assert!((f64::from(uv[0]) - want[0]).abs() < 1e-3, "{uv:?} {v}");
            assert!((f64::from(uv[1]) - want[1]).abs() < 1e-3, "{uv:?} {v}");
        }
        assert_eq!(set.materials[0].base_color, p.albedo.map(|c| c as f32));
        assert!(set.instances[0].casts_shadows);
    }
}

#[test]
fn the_same_seed_builds_the_same_vertices_and_another_seed_others() {
    assert_eq!(valley().build(), valley().build());
    assert_eq!(small().build(), small().build());
    let other = TerrainParams {
        seed: 2,
        ..valley()
    };
    let (a, b) = (valley().build(), other.build());
    assert_ne!(a.meshes[0].positions, b.meshes[0].positions);
    let differ = a.meshes[0]
        .positions
        .iter()
        .zip(&b.meshes[0].positions)
        .filter(|(p, q)| (p[1] - q[1]).abs() > 1.0)
        .count();
    assert!(differ > a.meshes[0].positions.len() / 2, "{differ}");
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn valley_text() -> String {
    std::fs::read_to_string(root().join("graphs/scenes/valley.ron")).expect("scene")
}

/// The errors of the valley with `from` replaced by `to`, and the line and column of `to`'s
/// value (what follows its `: `).
fn errors_at(from: &str, to: &str) -> (String, usize, usize) {
    let src = valley_text();
    assert_eq!(src.matches(from).count(), 1, "{from}");
    let bad = src.replace(from, to);
    let e = parse(Path::new("v.ron"), &bad)
        .expect_err("a bad terrain")
        .to_string();
    let (line, text) = bad
        .lines()
        .enumerate()
        .find(|(_, l)| l.contains(to))
        .expect("line");
    let column = text.find(to).expect("field") + to.find(": ").expect("value") + 3;
    (e, line + 1, column)
}

#[test]
fn bad_parameters_are_errors_at_their_field() {
    for (from, to, message) in [
        (
            "resolution: 192",
            "resolution: 0",
            "generated[0].resolution: 0 must be in [1, 1024]",
        ),
        (
            "resolution: 192",
            "resolution: 2000",
            "generated[0].resolution: 2000 must be in [1, 1024]",
        ),
        (
            "half_size: 12000.0",
            "half_size: 0.0",
            "generated[0].half_size: expected a finite number > 0, found 0",
        ),
        (
            "height: 600.0",
            "height: -1.0",
            "generated[0].height: -1.0 must be a height in [0, 1e15] m",
        ),
    ] {
        let (e, line, column) = errors_at(from, to);
        assert!(
            e.contains(&format!("v.ron:{line}:{column}: {message}")),
            "{to}: {e}"
        );
    }
    let (e, line, column) = errors_at("seed: 1,", "ridges: 1.5,");
    assert!(
        e.contains(&format!(
            "v.ron:{line}:{column}: generated[0].ridges: 1.5 must be in [0, 1]"
        )),
        "{e}"
    );
    // A terrain with every field left out is the default one.
    let start = valley_text().find("        Terrain(").expect("terrain");
    let end = valley_text()[start..].find("        ),\n").expect("end") + start + 11;
    let src = format!(
        "{}        Terrain(),\n{}",
        &valley_text()[..start],
        &valley_text()[end..]
    );
    let s = parse(Path::new("v.ron"), &src).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.meshes, TerrainParams::default().build());
}

/// Loads a shipped valley scene, checks what both share, and gives the camera's height above
/// the ground under it.
fn camera_above_ground(name: &str) -> (epigraph_scene::Scene, f64) {
    let s = load(&root().join("graphs/scenes").join(name)).unwrap_or_else(|e| panic!("{e}"));
    let p = valley();
    assert_eq!(s.meshes, p.build(), "{name}");
    assert_eq!(s.meshes.triangle_count(), 73_728);
    assert_eq!((s.camera.near, s.camera.far), (1.0, 30000.0));
    let LightKind::Directional { direction, .. } = s.light.kind else {
        panic!("{name}: a sun")
    };
    // A low sun in the west; the camera looks within 30 degrees of its azimuth, not at it.
    let sun = -direction;
    let elevation = sun.y.asin().to_degrees();
    assert!((5.0..15.0).contains(&elevation) && sun.x < -0.9, "{sun}");
    let flat = |v: DVec3| DVec3::new(v.x, 0.0, v.z).normalize();
    let off = flat(sun)
        .angle_between(flat(s.camera.forward()))
        .to_degrees();
    assert!(
        (10.0..30.0).contains(&off),
        "{name}: {off} degrees off the sun"
    );
    let e = s.camera.position;
    for (i, prim) in s.primitives.iter().enumerate() {
        let Shape::Box { center, half_size } = prim.shape else {
            panic!("{name}: boxes")
        };
        assert!(
            ((e - center).abs() - half_size).max_element() > 100.0,
            "{name}: the camera is within 100 m of box {i}"
        );
        // Every box stands in the ground: its bottom under the mesh round its footprint.
        let quad = 2.0 * p.half_size / f64::from(p.resolution);
        let reach = half_size + DVec3::splat(quad);
        for v in world_vertices(&p) {
            let d = (v - center).abs();
            if d.x <= reach.x && d.z <= reach.z {
                assert!(center.y - half_size.y < v.y, "box {i} floats at {v}");
            }
        }
        // And lies inside the shadow box, every corner.
        for k in 0..8 {
            let sign = DVec3::new(
                if k & 1 == 0 { -1.0 } else { 1.0 },
                if k & 2 == 0 { -1.0 } else { 1.0 },
                if k & 4 == 0 { -1.0 } else { 1.0 },
            );
            let uvz = s
                .light
                .shadow_coords(center + sign * half_size)
                .expect("ortho");
            assert!(
                uvz.min_element() > 0.0 && uvz.max_element() < 1.0,
                "{i}: {uvz}"
            );
        }
    }
    (s, e.y - p.height_at(e.x, e.z))
}

#[test]
fn the_valley_scenes_load_with_their_cameras_above_the_terrain() {
    let (ground, above) = camera_above_ground("valley.ron");
    assert!((above - 20.05).abs() < 0.01, "{above}");
    let uvz = ground
        .light
        .shadow_coords(ground.camera.position)
        .expect("ortho");
    assert!(uvz.min_element() > 0.0 && uvz.max_element() < 1.0, "{uvz}");
    let (air, above) = camera_above_ground("valley_air.ron");
    assert!((above - 1500.0).abs() < 0.1, "{above}");
    let down = -air.camera.forward().y.asin().to_degrees();
    assert!((down - 20.0).abs() < 0.1, "{down}");
    // The two differ only in the camera.
    assert_eq!(ground.light, air.light);
    assert_eq!(ground.primitives, air.primitives);
}
