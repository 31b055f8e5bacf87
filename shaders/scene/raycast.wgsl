// Ray casting of the scene's analytic primitives (crates/scene/src/primitive.rs).
#include "scene/bindings.wgsl"

const NO_HIT: f32 = 3.0e38;

struct Hit {
    // distance along the unit ray, NO_HIT when nothing was hit
    t: f32,
    // primitive index
    index: u32,
    normal: vec3<f32>,
}

fn miss() -> Hit {
    return Hit(NO_HIT, 0u, vec3(0.0));
}

fn hit_plane(p: Primitive, o: vec3<f32>, d: vec3<f32>, t_min: f32) -> Hit {
    let n = p.a.xyz;
    let denom = dot(n, d);
    if abs(denom) < 1e-12 {
        return miss();
    }
    let t = (p.a.w - dot(n, o)) / denom;
    if t <= t_min {
        return miss();
    }
    return Hit(t, 0u, n);
}

fn hit_sphere(p: Primitive, o: vec3<f32>, d: vec3<f32>, t_min: f32) -> Hit {
    let oc = o - p.a.xyz;
    let r = p.a.w;
    let b = dot(oc, d);
    let disc = b * b - (dot(oc, oc) - r * r);
    if disc < 0.0 {
        return miss();
    }
    let root = sqrt(disc);
    var t = -b - root;
    if t <= t_min {
        t = -b + root;
    }
    if t <= t_min {
        return miss();
    }
    return Hit(t, 0u, (oc + d * t) / r);
}

fn hit_box(p: Primitive, o_world: vec3<f32>, d: vec3<f32>, t_min: f32) -> Hit {
    let o = o_world - p.a.xyz;
    let h = p.b.xyz;
    let inv = 1.0 / d;
    let t0 = (-h - o) * inv;
    let t1 = (h - o) * inv;
    let near = min(t0, t1);
    let far = max(t0, t1);
    let t_enter = max(max(near.x, near.y), near.z);
    let t_exit = min(min(far.x, far.y), far.z);
    if t_enter > t_exit {
        return miss();
    }
    var t = t_enter;
    var pick = near;
    if t <= t_min {
        t = t_exit;
        pick = far;
    }
    if t <= t_min {
        return miss();
    }
    var n = vec3(0.0);
    let q = o + d * t;
    if pick.x == t {
        n.x = sign(q.x);
    } else if pick.y == t {
        n.y = sign(q.y);
    } else {
        n.z = sign(q.z);
    }
    return Hit(t, 0u, n);
}

fn hit_cylinder(p: Primitive, o_world: vec3<f32>, d: vec3<f32>, t_min: f32) -> Hit {
    let o = o_world - p.a.xyz;
    let r = p.a.w;
    let hh = p.b.x;
    var best = miss();
    let a = d.x * d.x + d.z * d.z;
    if a > 1e-12 {
        let b = o.x * d.x + o.z * d.z;
        let c = o.x * o.x + o.z * o.z - r * r;
        let disc = b * b - a * c;
        if disc >= 0.0 {
            let root = sqrt(disc);
            for (var k = 0; k < 2; k++) {
                let t = (-b + (f32(k) * 2.0 - 1.0) * root) / a;
                let q = o + d * t;
                if t > t_min && t < best.t && abs(q.y) <= hh {
                    best = Hit(t, 0u, vec3(q.x / r, 0.0, q.z / r));
                }
            }
        }
    }
    if abs(d.y) > 1e-12 {
        for (var k = 0; k < 2; k++) {
            let cap = (f32(k) * 2.0 - 1.0) * hh;
            let t = (cap - o.y) / d.y;
            let q = o + d * t;
            if t > t_min && t < best.t && q.x * q.x + q.z * q.z <= r * r {
                best = Hit(t, 0u, vec3(0.0, sign(cap), 0.0));
            }
        }
    }
    return best;
}

fn hit_primitive(p: Primitive, o: vec3<f32>, d: vec3<f32>, t_min: f32) -> Hit {
    switch p.kind.x {
        case SHAPE_PLANE: {
            return hit_plane(p, o, d, t_min);
        }
        case SHAPE_BOX: {
            return hit_box(p, o, d, t_min);
        }
        case SHAPE_SPHERE: {
            return hit_sphere(p, o, d, t_min);
        }
        default: {
            return hit_cylinder(p, o, d, t_min);
        }
    }
}

// Nearest hit over every primitive.
fn cast_scene(o: vec3<f32>, d: vec3<f32>, t_min: f32) -> Hit {
    var best = miss();
    for (var i = 0u; i < surfaces.counts.x; i++) {
        var h = hit_primitive(primitives[i], o, d, t_min);
        if h.t < best.t {
            h.index = i;
            best = h;
        }
    }
    return best;
}

// Ray of a light-space clip position (x, y in NDC): origin on the near plane and unit direction.
fn light_ray(ndc: vec2<f32>) -> array<vec3<f32>, 2> {
    let near = light.inv_view_proj * vec4(ndc, 0.0, 1.0);
    let far = light.inv_view_proj * vec4(ndc, 1.0, 1.0);
    let a = near.xyz / near.w;
    let b = far.xyz / far.w;
    return array(a, normalize(b - a));
}

// Colour of light passing the glass pane on the segment a -> b (white off the pane).
fn glass_transmittance(a: vec3<f32>, b: vec3<f32>) -> vec3<f32> {
    if surfaces.counts.y == 0u {
        return vec3(1.0);
    }
    let n = surfaces.glass_normal.xyz;
    let d = b - a;
    let denom = dot(n, d);
    if abs(denom) < 1e-12 {
        return vec3(1.0);
    }
    let t = dot(n, surfaces.glass_center.xyz - a) / denom;
    if t < 0.0 || t > 1.0 {
        return vec3(1.0);
    }
    let local = a + d * t - surfaces.glass_center.xyz;
    let u = (dot(surfaces.glass_u.xyz, local) / (surfaces.glass_u.w * surfaces.glass_u.w) + 1.0) * 0.5;
    let v = (dot(surfaces.glass_v.xyz, local) / (surfaces.glass_v.w * surfaces.glass_v.w) + 1.0) * 0.5;
    if u < 0.0 || u >= 1.0 || v < 0.0 || v >= 1.0 {
        return vec3(1.0);
    }
    let tiles = surfaces.counts.zw;
    let tx = min(u32(u * f32(tiles.x)), tiles.x - 1u);
    let ty = min(u32(v * f32(tiles.y)), tiles.y - 1u);
    let count = max(u32(surfaces.ambient.y), 1u);
    return surfaces.glass_colors[(ty * tiles.x + tx) % count].xyz;
}
