// Interpolation along slices, in the ratio of marched to unshadowed inscattering: every valid
// sample blends the shadowed fractions (1 - ratio) of its two interpolation sources (a
// ray-marching sample keeps its own) and stores it with, in alpha, whether it is defined (1)
// or its sources see no unshadowed light (0); unwarp multiplies 1 - fraction back by the
// pixel's own unshadowed value. Near a point or spot light the inscattering falls off as
// 1 / h and across a cone's edge it jumps, while the ratio stays smooth. Invalid samples get
// zero.
// Rule: interpolate.rs.
#include "epipolar/unshadowed.wgsl"

@group(0) @binding(3) var interpolation_source: texture_2d<u32>;
@group(0) @binding(4) var epipolar_z: texture_2d<f32>;
@group(0) @binding(5) var initial_inscatter: texture_2d<f32>;
@group(0) @binding(6) var interpolated_inscatter: texture_storage_2d<rgba16float, write>;
@group(0) @binding(7) var coordinates: texture_2d<f32>;
@group(0) @binding(8) var<uniform> medium: Medium;
@group(0) @binding(9) var point_light_table: texture_2d<f32>;
@group(0) @binding(10) var linear_clamp: sampler;

// The shadowed fraction of ray-marching sample `index` of the slice.
fn source_fraction(index: u32, slice: u32) -> vec4<f32> {
    let texel = vec2(index, slice);
    let ray = view_ray(textureLoad(coordinates, texel, 0).xy, textureLoad(epipolar_z, texel, 0).x);
    return shadowed_fraction(textureLoad(initial_inscatter, texel, 0).xyz, ray);
}

@compute @workgroup_size(64, 1)
fn interpolate_main(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.x >= epipolar.counts.y || id.y >= epipolar.counts.x {
        return;
    }
    var value = vec4(0.0);
    if sample_valid(textureLoad(epipolar_z, id.xy, 0).x) {
        let source = textureLoad(interpolation_source, id.xy, 0).x;
        let left = source & 0xFFFFu;
        let right = source >> 16u;
        let a = source_fraction(left, id.y);
        var b = a;
        var w = 0.0;
        if right > left {
            b = source_fraction(right, id.y);
            w = f32(id.x - left) / f32(right - left);
        }
        value = blend_fractions(a, b, w);
    }
    textureStore(interpolated_inscatter, id.xy, value);
}

// Blends two shadowed fractions by w; one that is not defined gives way to the other.
fn blend_fractions(a: vec4<f32>, b: vec4<f32>, w: f32) -> vec4<f32> {
    if a.w == 0.0 {
        return b;
    }
    if b.w == 0.0 {
        return a;
    }
    return mix(a, b, w);
}
