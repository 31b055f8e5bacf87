// Slice origin and direction in shadow-map UV: one thread per slice. The slice plane holds
// the camera, the direction to the light (negated light direction for a directional light)
// and the direction to the exit; its line in the light's projection plane (axis distance 1)
// is the slice's height map. Invalid slices get a zero direction. Rule: slice_uv.rs.
#include "epipolar/common.wgsl"
#include "epipolar/slice_plane.wgsl"

@group(0) @binding(3) var slice_end_points: texture_2d<f32>;
@group(0) @binding(4) var slice_uv: texture_storage_2d<rgba32float, write>;

const INVALID_SLICE_UV: vec4<f32> = vec4(INVALID_NDC, INVALID_NDC, 0.0, 0.0);

fn shadow_uv(p: vec3<f32>) -> vec2<f32> {
    let clip = light.view_proj * vec4(p, 1.0);
    let ndc = clip.xy / clip.w;
    return vec2(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5);
}

fn slice_origin_direction(ends: vec4<f32>) -> vec4<f32> {
    let kind = light.kind.x;
    if !slice_valid(ends) || (kind != LIGHT_SPOT && kind != LIGHT_DIRECTIONAL) {
        return INVALID_SLICE_UV;
    }
    let c = camera.position.xyz;
    let a = light.direction.xyz;
    var to_light = -a;
    if kind == LIGHT_SPOT {
        let towards = light.position.xyz - c;
        if length(towards) == 0.0 {
            return INVALID_SLICE_UV;
        }
        to_light = normalize(towards);
    }
    let plane = slice_plane(ends, to_light, a);
    if !plane.valid {
        return INVALID_SLICE_UV;
    }
    let n = plane.normal;
    let d = plane.line;
    var origin = c;
    var on_plane = c;
    if kind == LIGHT_SPOT {
        let centre = light.position.xyz + a;
        let towards = n - a * dot(n, a);
        let p0 = centre - towards * (dot(a, n) / dot(towards, towards));
        on_plane = p0;
        let to_camera = c - light.position.xyz;
        let cos_half = light.direction.w;
        let along = dot(to_camera, a);
        if !(along > 0.0 && along >= length(to_camera) * cos_half) {
            let radius = sqrt(1.0 - cos_half * cos_half) / cos_half;
            let v = p0 - centre;
            let half_b = dot(v, d);
            let disc = half_b * half_b - dot(v, v) + radius * radius;
            if disc < 0.0 {
                return INVALID_SLICE_UV;
            }
            origin = p0 + d * (-half_b - sqrt(disc));
        }
    }
    let w = (light.view_proj * vec4(on_plane, 1.0)).w;
    let s = (light.view_proj * vec4(d, 0.0)).xy / w;
    let step = vec2(s.x * 0.5, -s.y * 0.5);
    let major = max(abs(step.x), abs(step.y));
    if major < DEGENERATE {
        return INVALID_SLICE_UV;
    }
    // One texel along the major axis.
    return vec4(shadow_uv(origin), step / (major * light.radiance.w));
}

@compute @workgroup_size(64)
fn slice_uv_main(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.x >= epipolar.counts.x {
        return;
    }
    let ends = textureLoad(slice_end_points, vec2(id.x, 0u), 0);
    textureStore(slice_uv, vec2(id.x, 0u), slice_origin_direction(ends));
}
