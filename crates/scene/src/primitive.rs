//! Validated analytic primitives and their CPU ray intersection (the same tests the WGSL runs).

use glam::DVec3;

/// Primitive geometry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// `dot(normal, p) = offset`, unit normal.
    Plane {
        /// Unit normal.
        normal: DVec3,
        /// Offset along the normal.
        offset: f64,
    },
    /// Axis-aligned box.
    Box {
        /// Centre.
        center: DVec3,
        /// Half extents.
        half_size: DVec3,
    },
    /// Sphere.
    Sphere {
        /// Centre.
        center: DVec3,
        /// Radius.
        radius: f64,
    },
    /// Capped cylinder along world Y.
    Cylinder {
        /// Centre.
        center: DVec3,
        /// Radius.
        radius: f64,
        /// Half height.
        half_height: f64,
    },
}

/// A primitive with its diffuse albedo.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Primitive {
    /// Geometry.
    pub shape: Shape,
    /// Diffuse albedo, RGB in [0, 1].
    pub albedo: DVec3,
}

/// A ray hit: distance along a unit ray and the outward unit normal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// Distance from the ray origin.
    pub t: f64,
    /// Outward unit normal at the hit.
    pub normal: DVec3,
}

impl Shape {
    /// Stable numeric code shared with WGSL: 0 plane, 1 box, 2 sphere, 3 cylinder.
    pub fn code(&self) -> u32 {
        match self {
            Shape::Plane { .. } => 0,
            Shape::Box { .. } => 1,
            Shape::Sphere { .. } => 2,
            Shape::Cylinder { .. } => 3,
        }
    }

    /// Distance from `p` to the surface (inside or out).
    pub fn distance(&self, p: DVec3) -> f64 {
        match *self {
            Shape::Plane { normal, offset } => (normal.dot(p) - offset).abs(),
            Shape::Sphere { center, radius } => ((p - center).length() - radius).abs(),
            Shape::Box { center, half_size } => {
                let q = (p - center).abs() - half_size;
                (q.max(DVec3::ZERO).length() + q.max_element().min(0.0)).abs()
            }
            Shape::Cylinder {
                center,
                radius,
                half_height,
            } => {
                let o = p - center;
                let q = glam::DVec2::new(o.x.hypot(o.z) - radius, o.y.abs() - half_height);
                (q.max(glam::DVec2::ZERO).length() + q.max_element().min(0.0)).abs()
            }
        }
    }

    /// Nearest hit with t > `t_min` of the ray `origin + t * dir` (dir unit).
    pub fn intersect(&self, origin: DVec3, dir: DVec3, t_min: f64) -> Option<Hit> {
        match *self {
            Shape::Plane { normal, offset } => {
                let denom = normal.dot(dir);
                if denom.abs() < 1e-12 {
                    return None;
                }
                let t = (offset - normal.dot(origin)) / denom;
                (t > t_min).then_some(Hit { t, normal })
            }
            Shape::Sphere { center, radius } => {
                let oc = origin - center;
                let b = oc.dot(dir);
                let disc = b * b - (oc.length_squared() - radius * radius);
                if disc < 0.0 {
                    return None;
                }
                let root = disc.sqrt();
                [-b - root, -b + root]
                    .into_iter()
                    .find(|&t| t > t_min)
                    .map(|t| Hit {
                        t,
                        normal: (origin + dir * t - center) / radius,
                    })
            }
            Shape::Box { center, half_size } => {
                intersect_box(origin - center, dir, half_size, t_min)
            }
            Shape::Cylinder {
                center,
                radius,
                half_height,
            } => intersect_cylinder(origin - center, dir, radius, half_height, t_min),
        }
    }
}

/// Slab test against a box centred at the origin.
fn intersect_box(o: DVec3, d: DVec3, h: DVec3, t_min: f64) -> Option<Hit> {
    let inv = d.recip();
    let t0 = (-h - o) * inv;
    let t1 = (h - o) * inv;
    let near = t0.min(t1);
    let far = t0.max(t1);
    let t_enter = near.max_element();
    let t_exit = far.min_element();
    if t_enter > t_exit {
        return None;
    }
    let (t, pick) = if t_enter > t_min {
        (t_enter, near)
    } else if t_exit > t_min {
        (t_exit, far)
    } else {
        return None;
    };
    let axis = (0..3).find(|&i| pick[i] == t).unwrap_or(0);
    let mut normal = DVec3::ZERO;
    normal[axis] = (o[axis] + d[axis] * t).signum();
    Some(Hit { t, normal })
}

/// Side and caps of a Y-axis cylinder centred at the origin.
fn intersect_cylinder(o: DVec3, d: DVec3, r: f64, hh: f64, t_min: f64) -> Option<Hit> {
    let mut best: Option<Hit> = None;
    let mut consider = |t: f64, normal: DVec3| {
        if t > t_min && best.is_none_or(|b| t < b.t) {
            best = Some(Hit { t, normal });
        }
    };
    let a = d.x * d.x + d.z * d.z;
    if a > 1e-12 {
        let b = o.x * d.x + o.z * d.z;
        let c = o.x * o.x + o.z * o.z - r * r;
        let disc = b * b - a * c;
        if disc >= 0.0 {
            for t in [(-b - disc.sqrt()) / a, (-b + disc.sqrt()) / a] {
                let p = o + d * t;
                if p.y.abs() <= hh {
                    consider(t, DVec3::new(p.x / r, 0.0, p.z / r));
                }
            }
        }
    }
    if d.y.abs() > 1e-12 {
        for cap in [-hh, hh] {
            let t = (cap - o.y) / d.y;
            let p = o + d * t;
            if p.x * p.x + p.z * p.z <= r * r {
                consider(t, DVec3::new(0.0, cap.signum(), 0.0));
            }
        }
    }
    best
}

/// Nearest hit over a primitive list, with the index of the primitive hit.
pub fn cast(
    primitives: &[Primitive],
    origin: DVec3,
    dir: DVec3,
    t_min: f64,
) -> Option<(usize, Hit)> {
    primitives
        .iter()
        .enumerate()
        .filter_map(|(i, p)| p.shape.intersect(origin, dir, t_min).map(|h| (i, h)))
        .min_by(|a, b| a.1.t.total_cmp(&b.1.t))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_hit_from_outside_reports_entry_face() {
        let b = Shape::Box {
            center: DVec3::new(0.0, 0.0, -5.0),
            half_size: DVec3::new(1.0, 2.0, 0.5),
        };
        let hit = b.intersect(DVec3::ZERO, DVec3::NEG_Z, 0.0).unwrap();
        assert!((hit.t - 4.5).abs() < 1e-12);
        assert_eq!(hit.normal, DVec3::Z);
    }

    #[test]
    fn cylinder_cap_and_side_hits() {
        let c = Shape::Cylinder {
            center: DVec3::ZERO,
            radius: 0.5,
            half_height: 2.0,
        };
        let side = c
            .intersect(DVec3::new(-3.0, 1.0, 0.0), DVec3::X, 0.0)
            .unwrap();
        assert!((side.t - 2.5).abs() < 1e-12 && side.normal == DVec3::NEG_X);
        let cap = c
            .intersect(DVec3::new(0.1, 5.0, 0.0), DVec3::NEG_Y, 0.0)
            .unwrap();
        assert!((cap.t - 3.0).abs() < 1e-12 && cap.normal == DVec3::Y);
        assert!(c
            .intersect(DVec3::new(-3.0, 2.5, 0.0), DVec3::X, 0.0)
            .is_none());
    }

    #[test]
    fn distances_to_each_surface_from_inside_and_out() {
        let b = Shape::Box {
            center: DVec3::new(1.0, 0.0, 0.0),
            half_size: DVec3::new(1.0, 2.0, 3.0),
        };
        assert_eq!(b.distance(DVec3::new(1.5, 0.5, 0.0)), 0.5);
        assert_eq!(b.distance(DVec3::new(5.0, 6.0, 0.0)), 5.0);
        let c = Shape::Cylinder {
            center: DVec3::ZERO,
            radius: 1.0,
            half_height: 2.0,
        };
        assert_eq!(c.distance(DVec3::new(0.0, 1.75, 0.0)), 0.25);
        assert_eq!(c.distance(DVec3::new(4.0, 6.0, 0.0)), 5.0);
        let s = Shape::Sphere {
            center: DVec3::ZERO,
            radius: 2.0,
        };
        assert_eq!(s.distance(DVec3::new(0.0, 0.5, 0.0)), 1.5);
        let p = Shape::Plane {
            normal: DVec3::Y,
            offset: 1.0,
        };
        assert_eq!(p.distance(DVec3::new(7.0, -2.0, 3.0)), 3.0);
    }

    #[test]
    fn sphere_from_inside_hits_far_side() {
        let s = Shape::Sphere {
            center: DVec3::ZERO,
            radius: 2.0,
        };
        let hit = s.intersect(DVec3::ZERO, DVec3::X, 0.0).unwrap();
        assert!((hit.t - 2.0).abs() < 1e-12);
    }
}
