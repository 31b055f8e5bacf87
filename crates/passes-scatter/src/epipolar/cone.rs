//! The part of a view ray inside a spot light's cone, as `march_core.wgsl` finds it: the
//! shadow map covers only the cone between the light's near and far planes, and the rest of
//! the cone is lit without shadows.

use glam::Vec3;

/// A spot cone: apex, unit axis and cosine of the half-angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cone {
    /// Apex (the light).
    pub apex: Vec3,
    /// Unit axis.
    pub axis: Vec3,
    /// Cosine of the half-angle.
    pub cos_half: f32,
}

/// [s_in, s_out] of `origin + s dir` inside the cone, clamped to [0, length]; `s_in > s_out`
/// when the ray misses it. One interval, because a single nappe is convex.
pub fn cone_interval(cone: &Cone, origin: Vec3, dir: Vec3, length: f32) -> (f32, f32) {
    let cos2 = cone.cos_half * cone.cos_half;
    let c = origin - cone.apex;
    let va = dir.dot(cone.axis);
    let ca = c.dot(cone.axis);
    let empty = (1.0, 0.0);
    let big = 1.0e30f32;
    // In front of the apex: ca + s va >= 0.
    let mut front = (-big, big);
    if va > 0.0 {
        front.0 = -ca / va;
    } else if va < 0.0 {
        front.1 = -ca / va;
    } else if ca < 0.0 {
        return empty;
    }
    // Inside the double cone: qa s^2 + qb s + qc >= 0.
    let qa = va * va - cos2;
    let qb = 2.0 * (va * ca - cos2 * dir.dot(c));
    let qc = ca * ca - cos2 * c.dot(c);
    let mut inside = (-big, big);
    let disc = qb * qb - 4.0 * qa * qc;
    if qa.abs() < 1.0e-9 {
        if qb > 0.0 {
            inside.0 = -qc / qb;
        } else if qb < 0.0 {
            inside.1 = -qc / qb;
        } else if qc < 0.0 {
            return empty;
        }
    } else if disc < 0.0 {
        if qa < 0.0 {
            return empty;
        }
    } else {
        let r = disc.sqrt();
        let (r0, r1) = ((-qb - r) / (2.0 * qa), (-qb + r) / (2.0 * qa));
        let (lo, hi) = (r0.min(r1), r0.max(r1));
        if qa < 0.0 {
            inside = (lo, hi);
        } else if lo.min(front.1) - front.0 > front.1.min(big) - hi.max(front.0) {
            // Of the two half-lines outside the roots, the one on the front nappe.
            inside = (-big, lo);
        } else {
            inside = (hi, big);
        }
    }
    (
        inside.0.max(front.0).max(0.0),
        inside.1.min(front.1).min(length),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    const CONE: Cone = Cone {
        apex: Vec3::new(0.0, 5.0, -10.0),
        axis: Vec3::NEG_Y,
        cos_half: 0.866_025_4,
    };

    fn inside(p: Vec3) -> bool {
        let w = p - CONE.apex;
        w.dot(CONE.axis) >= w.length() * CONE.cos_half
    }

    /// The interval by scanning and bisection, for comparison.
    fn scanned(dir: Vec3, length: f32) -> Option<(f32, f32)> {
        let steps = 20000;
        let at = |i: i32| length * i as f32 / steps as f32;
        let hits: Vec<f32> = (0..=steps).map(at).filter(|s| inside(dir * *s)).collect();
        Some((*hits.first()?, *hits.last()?))
    }

    #[test]
    fn crossing_rays_match_a_scan() {
        let mut checked = 0;
        for (i, dir) in [
            Vec3::new(0.0, 0.2, -1.0),
            Vec3::new(0.1, 0.3, -1.0),
            Vec3::new(-0.2, 0.35, -1.0),
            Vec3::new(0.0, 0.45, -0.9),
            Vec3::new(0.05, 0.0, -1.0),
        ]
        .iter()
        .enumerate()
        {
            let dir = dir.normalize();
            let (a, b) = cone_interval(&CONE, Vec3::ZERO, dir, 30.0);
            match scanned(dir, 30.0) {
                Some((sa, sb)) => {
                    checked += 1;
                    assert!(
                        (a - sa).abs() < 3e-3 && (b - sb).abs() < 3e-3,
                        "ray {i}: ({a}, {b}) vs ({sa}, {sb})"
                    );
                }
                None => assert!(b - a < 1e-3, "ray {i} misses, got ({a}, {b})"),
            }
        }
        assert!(checked >= 3, "only {checked} rays hit the cone");
    }
}
