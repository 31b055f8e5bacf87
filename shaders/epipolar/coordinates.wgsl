// Coordinate texture and epipolar camera z: one thread per sample (x) of a slice (y).
// Samples off screen and samples of invalid slices get INVALID_NDC / INVALID_Z.
// Rule: coordinates.rs.
#include "epipolar/common.wgsl"

@group(0) @binding(3) var slice_end_points: texture_2d<f32>;
@group(0) @binding(4) var camera_z: texture_2d<f32>;
@group(0) @binding(5) var coordinates: texture_storage_2d<rg32float, write>;
@group(0) @binding(6) var epipolar_z: texture_storage_2d<r32float, write>;

// Camera z of the pixel containing p (nearest: no in-between depth at an edge).
fn camera_z_at(p: vec2<f32>) -> f32 {
    let size = vec2<i32>(textureDimensions(camera_z));
    let t = vec2<i32>(floor(vec2(p.x * 0.5 + 0.5, 0.5 - p.y * 0.5) * vec2<f32>(size)));
    return textureLoad(camera_z, clamp(t, vec2(0), size - vec2(1)), 0).x;
}

@compute @workgroup_size(64, 1)
fn coordinates_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let samples = epipolar.counts.y;
    if id.x >= samples || id.y >= epipolar.counts.x {
        return;
    }
    let ends = textureLoad(slice_end_points, vec2(id.y, 0u), 0);
    var p = vec2(INVALID_NDC);
    var z = INVALID_Z;
    // First and last samples land exactly on the entry and the exit.
    let t = f32(id.x) / f32(samples - 1u);
    let q = ends.xy * (1.0 - t) + ends.zw * t;
    if slice_valid(ends) && abs(q.x) <= 1.0 && abs(q.y) <= 1.0 {
        p = q;
        z = camera_z_at(q);
    }
    textureStore(coordinates, id.xy, vec4(p, 0.0, 0.0));
    textureStore(epipolar_z, id.xy, vec4(z, 0.0, 0.0, 0.0));
}
