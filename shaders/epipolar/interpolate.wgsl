// Interpolation along slices, in the ratio of marched to unshadowed inscattering: every valid
// sample blends the shadowed fractions (1 - ratio) of its two interpolation sources (a
// ray-marching sample keeps its own) and stores it with, in alpha, whether it is defined (1)
// or its sources see no unshadowed light (0); unwarp multiplies 1 - fraction back by the
// pixel's own unshadowed value. Near a point or spot light the inscattering falls off as
// 1 / h and across a cone's edge it jumps, while the ratio stays smooth. Invalid samples get
// zero. One entry point per light family: point and spot (table), the sun (closed form, no
// table bound). Rule: interpolate.rs.
#include "epipolar/unshadowed.wgsl"
#include "epipolar/interpolation_sources.wgsl"

@group(0) @binding(3) var interpolation_source: texture_2d<u32>;
@group(0) @binding(4) var epipolar_z: texture_2d<f32>;
@group(0) @binding(5) var initial_inscatter: texture_2d<f32>;
@group(0) @binding(6) var interpolated_inscatter: texture_storage_2d<rgba16float, write>;
@group(0) @binding(7) var coordinates: texture_2d<f32>;
@group(0) @binding(8) var<uniform> medium: Medium;
@group(0) @binding(9) var point_light_table: texture_2d<f32>;
@group(0) @binding(10) var linear_clamp: sampler;

// The view ray of ray-marching sample `index` of the slice, and its marched inscattering.
fn source_ray(index: u32, slice: u32) -> ViewRay {
    let texel = vec2(index, slice);
    return view_ray(textureLoad(coordinates, texel, 0).xy, textureLoad(epipolar_z, texel, 0).x);
}

fn source_marched(index: u32, slice: u32) -> vec3<f32> {
    return textureLoad(initial_inscatter, vec2(index, slice), 0).xyz;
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

// Stores the blend of the sources' fractions, given their unshadowed inscattering (the
// entry points differ only in how that is computed).
fn store_fraction(id: vec2<u32>, s: Sources, u_left: vec3<f32>, u_right: vec3<f32>) {
    if id.x >= epipolar.counts.y || id.y >= epipolar.counts.x {
        return;
    }
    var value = vec4(0.0);
    if s.valid {
        let a = shadowed_fraction(source_marched(s.left, id.y), u_left);
        let b = shadowed_fraction(source_marched(s.right, id.y), u_right);
        value = blend_fractions(a, b, s.w);
    }
    textureStore(interpolated_inscatter, id, value);
}

// Point and spot lights: the unshadowed values come from the table.
@compute @workgroup_size(64, 1)
fn interpolate_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let s = sources(id.xy);
    let u_left = unshadowed_positional(source_ray(s.left, id.y));
    store_fraction(id.xy, s, u_left, unshadowed_positional(source_ray(s.right, id.y)));
}

// A directional light: closed-form unshadowed values, no table bound.
@compute @workgroup_size(64, 1)
fn interpolate_directional_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let s = sources(id.xy);
    let u_left = unshadowed_directional(source_ray(s.left, id.y));
    store_fraction(id.xy, s, u_left, unshadowed_directional(source_ray(s.right, id.y)));
}
