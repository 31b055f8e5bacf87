// Slice origin and one-texel direction in the shadow-map UV of every marched cascade
// (epipolar_outdoor.ron): thread (slice, m) for cascade first + m. The sun is directional,
// so every cascade's projection is orthographic and one line direction serves a slice in
// all of them (slice_plane.wgsl); each cascade scales it to one of its own texels and
// starts it where the line from the camera enters its map (at the camera in the first
// marched cascade, which holds it), so that the R nodes of a tree row span the map. A line
// that misses the map, an invalid slice and
// degenerate planes get a zero direction, which the march reads as "walk the ray's own
// texels".
#include "epipolar/common.wgsl"
#include "epipolar/slice_plane.wgsl"
#include "common/cascades_types.wgsl"

@group(0) @binding(3) var slice_end_points: texture_2d<f32>;
@group(0) @binding(4) var slice_uv_cascades: texture_storage_2d<rgba32float, write>;
@group(0) @binding(5) var<uniform> cascades: Cascades;

const INVALID_CASCADE_UV: vec4<f32> = vec4(INVALID_NDC, INVALID_NDC, 0.0, 0.0);

fn cascade_uv(c: u32, p: vec4<f32>) -> vec2<f32> {
    let clip = cascades.world_to_shadow[c] * p;
    return vec2(clip.x * 0.5 + 0.5, 0.5 - clip.y * 0.5);
}

fn slice_in_cascade(ends: vec4<f32>, c: u32) -> vec4<f32> {
    let a = light.direction.xyz;
    if !slice_valid(ends) {
        return INVALID_CASCADE_UV;
    }
    let plane = slice_plane(ends, -a, a);
    if !plane.valid {
        return INVALID_CASCADE_UV;
    }
    let s = (cascades.world_to_shadow[c] * vec4(plane.line, 0.0)).xy;
    let step = vec2(s.x * 0.5, -s.y * 0.5);
    let major = max(abs(step.x), abs(step.y));
    if major < DEGENERATE {
        return INVALID_CASCADE_UV;
    }
    let size = f32(cascades.counts.z);
    let dir = step / (major * size);
    let origin = cascade_uv(c, vec4(camera.position.xyz, 1.0));
    // The line's span inside [0, 1]^2, in texel steps from the camera's point.
    var span = vec2(0.0, 1.0e30);
    for (var axis = 0u; axis < 2u; axis++) {
        if dir[axis] != 0.0 {
            let ta = -origin[axis] / dir[axis];
            let tb = (1.0 - origin[axis]) / dir[axis];
            span = vec2(max(span.x, min(ta, tb)), min(span.y, max(ta, tb)));
        } else if origin[axis] < 0.0 || origin[axis] > 1.0 {
            return INVALID_CASCADE_UV;
        }
    }
    if span.x > span.y {
        return INVALID_CASCADE_UV;
    }
    return vec4(origin + dir * span.x, dir);
}

@compute @workgroup_size(64, 1)
fn slice_uv_cascades_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let marched = cascades.counts.x - cascades.counts.y;
    if id.x >= epipolar.counts.x || id.y >= marched {
        return;
    }
    let ends = textureLoad(slice_end_points, vec2(id.x, 0u), 0);
    textureStore(slice_uv_cascades, id.xy, slice_in_cascade(ends, cascades.counts.y + id.y));
}
