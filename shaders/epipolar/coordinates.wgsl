// Coordinate texture and epipolar camera z: one thread per sample (x) of a slice (y).
// Samples off screen and samples of invalid slices get INVALID_NDC / INVALID_Z.
// Rule: coordinates.rs.
#include "epipolar/common.wgsl"

@group(0) @binding(3) var slice_end_points: texture_2d<f32>;
@group(0) @binding(4) var camera_z: texture_2d<f32>;
@group(0) @binding(5) var coordinates: texture_storage_2d<rg32float, write>;
@group(0) @binding(6) var epipolar_z: texture_storage_2d<r32float, write>;

// Bilinear from four loads, clamped at the edges, so the CPU reference matches exactly.
fn camera_z_at(p: vec2<f32>) -> f32 {
    let size = vec2<i32>(textureDimensions(camera_z));
    let t = ndc_to_texel(p, vec2<f32>(size));
    let t0 = floor(t);
    let f = t - t0;
    let i0 = vec2<i32>(t0);
    let hi = size - vec2(1);
    let a = clamp(i0, vec2(0), hi);
    let b = clamp(i0 + vec2(1), vec2(0), hi);
    let z00 = textureLoad(camera_z, vec2(a.x, a.y), 0).x;
    let z10 = textureLoad(camera_z, vec2(b.x, a.y), 0).x;
    let z01 = textureLoad(camera_z, vec2(a.x, b.y), 0).x;
    let z11 = textureLoad(camera_z, vec2(b.x, b.y), 0).x;
    let top = z00 * (1.0 - f.x) + z10 * f.x;
    let bottom = z01 * (1.0 - f.x) + z11 * f.x;
    return top * (1.0 - f.y) + bottom * f.y;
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
