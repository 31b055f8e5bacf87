// Temporal reprojection (docs/methods.md): each cell's new density, sampled at this frame's
// jittered point, is blended with what the previous frame's grid held at the cell's centre,
// found through the previous camera, so that the jittered samples average over frames. A
// centre the previous grid did not cover starts over from the new sample.
#include "common/scene_types.wgsl"
#include "froxel/history.wgsl"

@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> history: FroxelHistory;
@group(0) @binding(2) var froxel_density: texture_3d<f32>;
@group(0) @binding(3) var froxel_history: texture_3d<f32>;
@group(0) @binding(4) var linear_clamp: sampler;
@group(0) @binding(5) var froxel_resolved: texture_storage_3d<rgba16float, write>;

#include "froxel/grid.wgsl"

// Weight of the previous frames in the blend (the graph's froxel.history_weight).
override HISTORY_WEIGHT: f32 = 0.9;

// Texture coordinates of world point p in the previous frame's grid of `dims` cells; w = 1
// when p lies inside it.
fn previous_coords(p: vec3<f32>, dims: vec3<f32>) -> vec4<f32> {
    let clip = history.prev_view_proj * vec4(p, 1.0);
    if clip.w <= 0.0 {
        return vec4(0.0);
    }
    let ndc = clip.xy / clip.w;
    let pixel = vec2(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5) * camera.screen.xy;
    let z = dot(p - history.prev_position.xyz, history.prev_forward.xyz);
    let at = vec3(pixel / (TILE * dims.xy), depth_slice(z, dims.z) / dims.z);
    let inside = all(at >= vec3(0.0)) && all(at <= vec3(1.0));
    return vec4(at, select(0.0, 1.0, inside));
}

@compute @workgroup_size(4, 4, 4)
fn froxel_reproject_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let dims = textureDimensions(froxel_resolved);
    if any(id >= dims) {
        return;
    }
    let size = vec3<f32>(dims);
    let current = textureLoad(froxel_density, id, 0);
    let previous = previous_coords(grid_point(vec3<f32>(id) + 0.5, size.z), size);
    var resolved = current;
    if history.prev_position.w > 0.0 && previous.w > 0.0 {
        let old = textureSampleLevel(froxel_history, linear_clamp, previous.xyz, 0.0);
        resolved = mix(current, old, HISTORY_WEIGHT);
    }
    textureStore(froxel_resolved, id, resolved);
}
