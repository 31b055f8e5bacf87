// Coordinate texture and epipolar camera z: one thread per sample (x) of a slice (y).
// Samples off screen and samples of invalid slices get INVALID_NDC / INVALID_Z.
// Rule: coordinates.rs.
#include "epipolar/common.wgsl"

@group(0) @binding(3) var slice_end_points: texture_2d<f32>;
@group(0) @binding(4) var camera_z: texture_2d<f32>;
@group(0) @binding(5) var coordinates: texture_storage_2d<rg32float, write>;
@group(0) @binding(6) var epipolar_z: texture_storage_2d<r32float, write>;

// Camera z of a pixel, clamped at the screen's edges.
fn z_texel(t: vec2<i32>) -> f32 {
    let size = vec2<i32>(textureDimensions(camera_z));
    return textureLoad(camera_z, clamp(t, vec2(0), size - vec2(1)), 0).x;
}

// Camera z at p: the nearest of the four pixel centres around it. On a surface the depth
// between pixel centres lies within theirs, so the sample's ray ends at or before the surface
// it looks at: a ray that ran past it would cross shadowed medium behind the surface and
// darken the shadowed fraction every pixel near it borrows. At an edge it takes the front
// side's depth, never one in between that no surface has.
fn camera_z_at(p: vec2<f32>) -> f32 {
    let size = vec2<i32>(textureDimensions(camera_z));
    let t = vec2<i32>(floor(vec2(p.x * 0.5 + 0.5, 0.5 - p.y * 0.5) * vec2<f32>(size) - 0.5));
    let top = min(z_texel(t), z_texel(t + vec2(1, 0)));
    let bottom = min(z_texel(t + vec2(0, 1)), z_texel(t + vec2(1, 1)));
    return min(top, bottom);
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
