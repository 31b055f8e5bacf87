// Walking a view ray through the sun's cascaded shadow maps (epipolar_outdoor.ron): the
// ray's piece in each cascade (its view-depth range, clipped to the cascade's light box)
// with shadow-map UV and depth at both ends, and PCF visibility in a cascade's layer. The
// first marched cascade, which holds the camera, starts at the camera.
// The including shader declares `cascades`, `cascade_shadow` and `shadow_compare`.
#include "common/cascades_types.wgsl"

// A ray's piece in one cascade: km along the ray, UV and depth at both ends.
struct CascadePiece {
    valid: bool,
    t: vec2<f32>,
    uv_a: vec2<f32>,
    uv_b: vec2<f32>,
    depth: vec2<f32>,
}

fn shadow_clip(c: u32, ray: OutdoorRay, t: f32) -> vec3<f32> {
    let p = ray.origin + ray.dir * (t * ray.world_per_km);
    return (cascades.world_to_shadow[c] * vec4(p, 1.0)).xyz;
}

// The piece of the ray's [0, reach] (km) that cascade c covers; `from_camera` starts it at
// the camera (the first marched cascade) instead of at its near view depth.
fn cascade_piece(ray: OutdoorRay, c: u32, from_camera: bool, reach: f32) -> CascadePiece {
    var piece: CascadePiece;
    piece.valid = false;
    let along = max(dot(ray.dir, camera.forward.xyz), 1.0e-6);
    let km = atmosphere.origin.w / along;
    let near = select(cascades.ranges[c].x * km, 0.0, from_camera);
    var t = vec2(max(near, 0.0), min(cascades.ranges[c].y * km, reach));
    if t.y <= t.x {
        return piece;
    }
    // Clip to the light box: |x|, |y| <= 1, 0 <= z <= 1, each linear along the ray.
    let ca = shadow_clip(c, ray, t.x);
    let cb = shadow_clip(c, ray, t.y);
    let fa = array<f32, 6>(1.0 + ca.x, 1.0 - ca.x, 1.0 + ca.y, 1.0 - ca.y, ca.z, 1.0 - ca.z);
    let fb = array<f32, 6>(1.0 + cb.x, 1.0 - cb.x, 1.0 + cb.y, 1.0 - cb.y, cb.z, 1.0 - cb.z);
    var u = vec2(0.0, 1.0);
    for (var i = 0u; i < 6u; i++) {
        if fa[i] < 0.0 && fb[i] < 0.0 {
            return piece;
        }
        if fa[i] < 0.0 {
            u.x = max(u.x, fa[i] / (fa[i] - fb[i]));
        } else if fb[i] < 0.0 {
            u.y = min(u.y, fa[i] / (fa[i] - fb[i]));
        }
    }
    if u.x >= u.y {
        return piece;
    }
    let a = mix(ca, cb, u.x);
    let b = mix(ca, cb, u.y);
    piece.valid = true;
    piece.t = mix(vec2(t.x), vec2(t.y), u);
    piece.uv_a = vec2(a.x * 0.5 + 0.5, 0.5 - a.y * 0.5);
    piece.uv_b = vec2(b.x * 0.5 + 0.5, 0.5 - b.y * 0.5);
    piece.depth = vec2(a.z, b.z);
    return piece;
}

fn cascade_pcf(c: u32, uv: vec2<f32>, depth: f32) -> f32 {
    return textureSampleCompareLevel(cascade_shadow, shadow_compare, uv, c, depth);
}
