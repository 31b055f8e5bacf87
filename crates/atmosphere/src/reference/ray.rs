//! Sphere intersections, heights along rays and the part of a ray inside the atmosphere, in forms that avoid cancellation.

use glam::DVec3;

/// a^2 - b^2 as (a - b)(a + b), exact to rounding even when a and b are close.
#[inline]
pub(super) fn diff_sq(a: f64, b: f64) -> f64 {
    (a - b) * (a + b)
}

/// The distances t at which the ray from radius `r` with direction cosine `mu` meets the
/// sphere of radius `rho`: the roots of t^2 + 2 r mu t + (r^2 - rho^2) = 0, ascending, or
/// `None` where the line misses it. The root of larger magnitude comes from the quadratic
/// formula without cancellation, the other from the product of the roots.
#[inline]
pub(super) fn sphere_roots(r: f64, mu: f64, rho: f64) -> Option<(f64, f64)> {
    let b = r * mu;
    let c = diff_sq(r, rho);
    let disc = b * b - c;
    if disc < 0.0 {
        return None;
    }
    let q = if b >= 0.0 {
        -(b + disc.sqrt())
    } else {
        disc.sqrt() - b
    };
    if q == 0.0 {
        return Some((0.0, 0.0));
    }
    let (t1, t2) = (q, c / q);
    Some((t1.min(t2), t1.max(t2)))
}

/// Whether the ray from radius `r` (at or above the ground) with cosine `mu` meets the ground
/// sphere of radius `ground`. A ray tangent to the ground counts as meeting it only when it
/// heads down (mu < 0).
#[inline]
pub(super) fn hits_ground(r: f64, mu: f64, ground: f64) -> bool {
    mu < 0.0 && (r * mu) * (r * mu) - diff_sq(r, ground) >= 0.0
}

/// The radius at distance `t` along the ray from radius `r` with cosine `mu`.
#[inline]
pub(super) fn radius_at(r: f64, mu: f64, t: f64) -> f64 {
    (r * r + t * (t + 2.0 * r * mu)).max(0.0).sqrt()
}

/// The height above the ground sphere of radius `ground` at distance `t` along the ray, as
/// (r_t^2 - ground^2) / (r_t + ground) with r_t^2 - ground^2 = (r - ground)(r + ground) +
/// t (t + 2 r mu), so that heights near the ground keep their digits.
#[inline]
pub(super) fn height_at(r: f64, mu: f64, t: f64, ground: f64) -> f64 {
    let rt = radius_at(r, mu, t);
    (diff_sq(r, ground) + t * (t + 2.0 * r * mu)) / (rt + ground)
}

/// The part of a ray inside the atmosphere: distances `start` to `end` from its origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Span {
    /// Where the ray is first inside the top sphere (0 if it starts inside).
    pub start: f64,
    /// Where it leaves the top, meets the ground, or reaches the distance limit.
    pub end: f64,
    /// Whether `end` is on the ground.
    pub ground: bool,
}

/// The span of the ray from radius `r` (not below `ground`) with cosine `mu` that lies between
/// the ground and the top, cut at distance `limit`; `None` where that is empty.
pub(super) fn shell_span(ground: f64, top: f64, r: f64, mu: f64, limit: f64) -> Option<Span> {
    let (near_top, far_top) = sphere_roots(r, mu, top)?;
    let start = if r > top {
        // Outside: only a ray heading in towards the near crossing enters.
        if near_top < 0.0 {
            return None;
        }
        near_top
    } else {
        0.0
    };
    let mut end = far_top;
    let mut on_ground = false;
    if hits_ground(r, mu, ground) {
        if let Some((near_ground, _)) = sphere_roots(r, mu, ground) {
            if near_ground >= start && near_ground <= end {
                end = near_ground;
                on_ground = true;
            }
        }
    }
    if end > limit {
        end = limit;
        on_ground = false;
    }
    (end > start).then_some(Span {
        start,
        end,
        ground: on_ground,
    })
}

/// The ray `origin + t dir` (unit `dir`) against the cylinders about the axis through the
/// centre along the unit `sun`: on their night side (p . sun < 0) a point at a cylinder's
/// radius sends its ray towards the sun grazing that radius; the ground's radius gives the
/// surface of the planet's shadow.
pub(super) struct SunCylinders {
    origin: DVec3,
    dir: DVec3,
    sun: DVec3,
    /// |b|^2, b . a and |a| for a, b the parts of origin and dir across the axis.
    qa: f64,
    qb: f64,
    across: f64,
}

impl SunCylinders {
    pub fn new(origin: DVec3, dir: DVec3, sun: DVec3) -> SunCylinders {
        let a = origin - sun * origin.dot(sun);
        let b = dir - sun * dir.dot(sun);
        SunCylinders {
            origin,
            dir,
            sun,
            qa: b.length_squared(),
            qb: a.dot(b),
            across: a.length(),
        }
    }

    /// Distances in (`from`, `to`) where the ray crosses the night side of the cylinder of
    /// radius `radius`: the roots of |a + t b|^2 = radius^2 with p(t) . sun < 0.
    pub fn crossings(&self, radius: f64, from: f64, to: f64) -> [Option<f64>; 2] {
        let mut out = [None, None];
        if self.qa <= 1e-24 {
            return out;
        }
        let qc = diff_sq(self.across, radius);
        let disc = self.qb * self.qb - self.qa * qc;
        if disc < 0.0 {
            return out;
        }
        let q = if self.qb >= 0.0 {
            -(self.qb + disc.sqrt())
        } else {
            disc.sqrt() - self.qb
        };
        if q == 0.0 {
            return out;
        }
        for (slot, t) in out.iter_mut().zip([q / self.qa, qc / q]) {
            if t > from && t < to && (self.origin + self.dir * t).dot(self.sun) < 0.0 {
                *slot = Some(t);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_lie_on_the_sphere() {
        for &(r, mu, rho) in &[
            (6_360_000.0, 0.3, 6_460_000.0),
            (6_360_001.0, -0.01, 6_360_000.0),
            (6_500_000.0, -0.5, 6_460_000.0),
            (6_400_000.0, 1e-9, 6_460_000.0),
        ] {
            let (t1, t2) = sphere_roots(r, mu, rho).unwrap();
            for t in [t1, t2] {
                let rt = radius_at(r, mu, t);
                assert!((rt - rho).abs() < 1e-6, "{r} {mu} {rho}: {t} gives {rt}");
            }
        }
    }

    #[test]
    fn heights_near_the_ground_keep_their_digits() {
        let (r, ground) = (6_360_000.5, 6_360_000.0);
        let h = height_at(r, 0.0, 1.0, ground);
        // r_t^2 = r^2 + 1, so h = 0.5 + 1 / (2 r) to first order.
        assert!((h - (0.5 + 1.0 / (2.0 * r))).abs() < 1e-12, "{h}");
    }

    #[test]
    fn spans_stop_at_the_ground_or_the_top() {
        let (g, t) = (1_000_000.0, 1_500_000.0);
        let up = shell_span(g, t, g, 1.0, f64::INFINITY).unwrap();
        assert!((up.end - 500_000.0).abs() < 1e-6 && !up.ground);
        let down = shell_span(g, t, 1_200_000.0, -1.0, f64::INFINITY).unwrap();
        assert!((down.end - 200_000.0).abs() < 1e-6 && down.ground);
        let from_space = shell_span(g, t, 2_000_000.0, -1.0, f64::INFINITY).unwrap();
        assert!((from_space.start - 500_000.0).abs() < 1e-6);
        assert!((from_space.end - 1_000_000.0).abs() < 1e-6 && from_space.ground);
        assert!(shell_span(g, t, 2_000_000.0, 0.1, f64::INFINITY).is_none());
        let cut = shell_span(g, t, g, 1.0, 1000.0).unwrap();
        assert_eq!(cut.end, 1000.0);
    }

    #[test]
    fn shadow_crossings_are_on_the_cylinder() {
        let sun = DVec3::X;
        let origin = DVec3::new(-3_000_000.0, -2_000_000.0, 0.0);
        let dir = DVec3::Y;
        let [a, b] = SunCylinders::new(origin, dir, sun).crossings(1_000_000.0, 0.0, 1e9);
        let (a, b) = (a.unwrap(), b.unwrap());
        assert!((a.min(b) - 1_000_000.0).abs() < 1e-6);
        assert!((a.max(b) - 3_000_000.0).abs() < 1e-6);
        // The day side has no shadow.
        let day = DVec3::new(3_000_000.0, -2_000_000.0, 0.0);
        let day = SunCylinders::new(day, dir, sun);
        assert_eq!(day.crossings(1_000_000.0, 0.0, 1e9), [None, None]);
    }
}
