//! Ray casts against triangle meshes, for tests that check meshes against what they model.

use epigraph_scene::mesh::MeshSet;
use glam::DVec3;

/// Nearest hit distance of a ray against every triangle (Moller-Trumbore in f64).
pub fn mesh_hit(set: &MeshSet, o: DVec3, d: DVec3) -> Option<f64> {
    let mut best: Option<f64> = None;
    for instance in &set.instances {
        let mesh = &set.meshes[instance.mesh];
        let p = |i: u32| {
            let v = mesh.positions[i as usize].map(f64::from);
            instance.world.transform_point3(DVec3::from(v))
        };
        for t in mesh.indices.chunks(3) {
            let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
            let (e1, e2) = (b - a, c - a);
            let q = d.cross(e2);
            let det = e1.dot(q);
            if det.abs() < 1e-12 {
                continue;
            }
            let s = o - a;
            let u = s.dot(q) / det;
            let r = s.cross(e1);
            let v = d.dot(r) / det;
            let dist = e2.dot(r) / det;
            if u >= 0.0 && v >= 0.0 && u + v <= 1.0 && dist > 0.0 {
                best = Some(best.map_or(dist, |b: f64| b.min(dist)));
            }
        }
    }
    best
}
