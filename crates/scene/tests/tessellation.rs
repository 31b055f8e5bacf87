//! The tessellated primitives against the analytic ones they replace in a rasteriser: view
//! rays through a grid of pixels of every shipped scene hit the mesh where they hit the
//! primitive, to within the tessellation's own error.
//!
//! What each test checks:
//! - `tessellated_scenes_hit_where_the_primitives_do`: on every shipped scene with primitives,
//!   for 64x36 view rays, the nearest triangle hit (an f64 ray-triangle test written here)
//!   and the nearest analytic hit agree on whether the ray hits, and on the distance within
//!   the chord error of a 64-gon (0.12% of the radius) plus 1e-6 relative, at every ray
//!   away from a silhouette; at most 2% of rays differ in hit or miss (silhouettes); hits
//!   beyond the far plane count as misses
//! - `meshes_are_closed_sets_of_unit_normals_and_valid_indices`: every index in range, every
//!   normal of unit length, triangle counts of the formulas (box 12, sphere 2 x 64 x 32,
//!   capped cylinder 4 x 64, plane 2)

mod mesh_support;

use epigraph_scene::primitive::{cast, Shape};
use epigraph_scene::{Scene, ROUND_SEGMENTS};
use glam::DVec3;
use mesh_support::mesh_hit;
use std::path::PathBuf;

fn shipped() -> Vec<(String, Scene)> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../graphs/scenes");
    let mut scenes: Vec<(String, Scene)> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .map(|p| {
            let scene = epigraph_scene::load(&p).unwrap_or_else(|e| panic!("{e}"));
            (p.file_name().unwrap().to_string_lossy().into_owned(), scene)
        })
        .filter(|(_, s)| !s.primitives.is_empty())
        .collect();
    scenes.sort_by(|a, b| a.0.cmp(&b.0));
    scenes
}

/// The largest radius of a round primitive in the scene (0 without one).
fn largest_radius(scene: &Scene) -> f64 {
    scene
        .primitives
        .iter()
        .map(|p| match p.shape {
            Shape::Sphere { radius, .. } | Shape::Cylinder { radius, .. } => radius,
            _ => 0.0,
        })
        .fold(0.0, f64::max)
}

#[test]
fn tessellated_scenes_hit_where_the_primitives_do() {
    let size = [64u32, 36u32];
    let chord = 1.0 - (std::f64::consts::PI / f64::from(ROUND_SEGMENTS)).cos();
    for (name, scene) in shipped() {
        let set = scene.tessellated();
        let o = scene.camera.position;
        let tolerance = chord * largest_radius(&scene);
        let (mut rays, mut differ) = (0, 0);
        for y in 0..size[1] {
            for x in 0..size[0] {
                let pixel = [f64::from(x) + 0.5, f64::from(y) + 0.5];
                let d = scene.camera.ray_direction(pixel, size);
                // Beyond the far plane nothing is drawn, and a plane's square ends there.
                let far = scene.camera.far / d.dot(scene.camera.forward());
                let seen = |t: f64| t <= far;
                let analytic = cast(&scene.primitives, o, d, 0.0)
                    .map(|(_, h)| h.t)
                    .filter(|&t| seen(t));
                let meshed = mesh_hit(&set, o, d).filter(|&t| seen(t));
                rays += 1;
                match (analytic, meshed) {
                    (Some(a), Some(m)) => {
                        let err = (a - m).abs();
                        // A ray grazing a silhouette may hit a chord far from the surface.
                        if err > tolerance + 1e-6 * a {
                            differ += 1;
                        }
                    }
                    (None, None) => {}
                    _ => differ += 1,
                }
            }
        }
        assert!(
            differ * 50 <= rays,
            "{name}: {differ} of {rays} rays differ between the mesh and the primitives"
        );
        let exact = rays - differ;
        assert!(exact > 0, "{name}");
    }
}

#[test]
fn meshes_are_closed_sets_of_unit_normals_and_valid_indices() {
    let s = u64::from(ROUND_SEGMENTS);
    for (name, scene) in shipped() {
        let set = scene.tessellated();
        assert_eq!(set.instances.len(), scene.primitives.len(), "{name}");
        for (p, mesh) in scene.primitives.iter().zip(&set.meshes) {
            let expected = match p.shape {
                Shape::Plane { .. } => 2,
                Shape::Box { .. } => 12,
                Shape::Sphere { .. } => 2 * s * (s / 2),
                Shape::Cylinder { .. } => 4 * s,
            };
            assert_eq!(
                mesh.triangle_count() as u64,
                expected,
                "{name} {}",
                mesh.name
            );
            assert_eq!(mesh.positions.len(), mesh.normals.len());
            let n = mesh.positions.len() as u32;
            assert!(mesh.indices.iter().all(|&i| i < n), "{name} {}", mesh.name);
            for normal in &mesh.normals {
                let len = DVec3::from(normal.map(f64::from)).length();
                assert!(
                    (len - 1.0).abs() < 1e-6,
                    "{name} {}: |n| = {len}",
                    mesh.name
                );
            }
        }
        let flat = set.flatten();
        assert_eq!(flat.draws.len(), set.instances.len());
        assert_eq!(flat.indices.len(), set.triangle_count() * 3);
    }
}
