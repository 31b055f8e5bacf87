// Shadow map: one light ray per texel (perspective for point and spot lights, orthographic for
// directional), depth of the nearest opaque hit in light clip space, 1 where nothing is hit.
// Each hit is pushed back by its slope bias (below), as the rasterised pass's depth bias does.
#include "scene/raycast.wgsl"

struct FullscreenIn {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

// Slope bias in texels of depth slope: 2 x the larger of the tangent plane's depth changes over
// one texel in x and in y covers the 2 x 2 PCF footprint's farthest texel (at most one texel
// in each axis away), so medium just above a surface is not shadowed by that same surface.
// The rasterised shadow pass sets the same slope_bias in graphs/frame.ron.
const SLOPE_BIAS: f32 = 2.0;

// Light clip depth of a world point.
fn light_depth(p: vec3<f32>) -> f32 {
    let clip = light.view_proj * vec4(p, 1.0);
    return clip.z / clip.w;
}

// Depth change of the plane through p with normal n from the texel ray at ndc to the one at
// ndc + step; 0 where the neighbouring ray runs along the plane.
fn plane_depth_step(ndc: vec2<f32>, step: vec2<f32>, p: vec3<f32>, n: vec3<f32>, depth: f32) -> f32 {
    let ray = light_ray(ndc + step);
    let denom = dot(ray[1], n);
    if abs(denom) < 1.0e-6 {
        return 0.0;
    }
    let q = ray[0] + ray[1] * (dot(p - ray[0], n) / denom);
    return abs(light_depth(q) - depth);
}

@fragment
fn shadow_map_main(in: FullscreenIn) -> @builtin(frag_depth) f32 {
    let ndc = vec2(in.uv.x * 2.0 - 1.0, 1.0 - in.uv.y * 2.0);
    let ray = light_ray(ndc);
    let hit = cast_scene(ray[0], ray[1], 0.0);
    if hit.t >= NO_HIT {
        return 1.0;
    }
    let p = ray[0] + ray[1] * hit.t;
    let depth = light_depth(p);
    let texel = 2.0 / light.radiance.w;
    let slope = max(
        plane_depth_step(ndc, vec2(texel, 0.0), p, hit.normal, depth),
        plane_depth_step(ndc, vec2(0.0, texel), p, hit.normal, depth),
    );
    return clamp(depth + SLOPE_BIAS * slope, 0.0, 1.0);
}
