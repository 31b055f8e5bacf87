// The part of a view ray inside a spot light's cone: what the march's outside part and the
// unshadowed integral (unshadowed.wgsl) treat as lit. Mirrors cone.rs.
#include "epipolar/common.wgsl"

// The part of the ray inside the spot cone, clamped to [0, length]: one interval, because a
// single nappe is convex (x > y when the ray misses it).
fn cone_interval(ray: ViewRay) -> vec2<f32> {
    let a = light.direction.xyz;
    let cos2 = light.direction.w * light.direction.w;
    let c = ray.origin - light.position.xyz;
    let v = ray.dir;
    let va = dot(v, a);
    let ca = dot(c, a);
    let empty = vec2(1.0, 0.0);
    let big = 1.0e30;
    // In front of the apex: ca + s va >= 0.
    var front = vec2(-big, big);
    if va > 0.0 {
        front.x = -ca / va;
    } else if va < 0.0 {
        front.y = -ca / va;
    } else if ca < 0.0 {
        return empty;
    }
    // Inside the double cone: qa s^2 + qb s + qc >= 0.
    let qa = va * va - cos2;
    let qb = 2.0 * (va * ca - cos2 * dot(v, c));
    let qc = ca * ca - cos2 * dot(c, c);
    var inside = vec2(-big, big);
    let disc = qb * qb - 4.0 * qa * qc;
    if abs(qa) < 1.0e-9 {
        if qb > 0.0 {
            inside.x = -qc / qb;
        } else if qb < 0.0 {
            inside.y = -qc / qb;
        } else if qc < 0.0 {
            return empty;
        }
    } else if disc < 0.0 {
        if qa < 0.0 {
            return empty;
        }
    } else {
        let r = sqrt(disc);
        let lo = min((-qb - r) / (2.0 * qa), (-qb + r) / (2.0 * qa));
        let hi = max((-qb - r) / (2.0 * qa), (-qb + r) / (2.0 * qa));
        if qa < 0.0 {
            inside = vec2(lo, hi);
        } else if min(hi, front.y) - max(-big, front.x) > min(big, front.y) - max(hi, front.x) {
            // Of the two half-lines outside the roots, the one on the front nappe.
            inside = vec2(-big, lo);
        } else {
            inside = vec2(hi, big);
        }
    }
    return vec2(max(max(inside.x, front.x), 0.0), min(min(inside.y, front.y), ray.length));
}
