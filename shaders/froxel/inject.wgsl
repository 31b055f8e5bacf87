// Light injection; the pass's define COLORED picks the stained glass (the light-colour
// texture tints each cell's light) or white light, and TEMPORAL a jittered point in each cell
// (the host's sequence, for the reprojection) or its centre, and SHADOWED whether a shadow
// map is read (a scene with nothing to shadow has none), so each binds only what it reads.
#include "common/scene_types.wgsl"

#if COLORED
@group(0) @binding(6) var light_color: texture_2d<f32>;
@group(0) @binding(7) var linear_clamp: sampler;

// The light colour's mip the current cell reads: a cell spans many shadow-map texels, and
// one sample of level 0 would alias the glass's pattern.
var<private> color_lod: f32 = 0.0;

fn shaft_color(uv: vec2<f32>) -> vec3<f32> {
    return textureSampleLevel(light_color, linear_clamp, uv, color_lod).xyz;
}

fn prepare_cell(cell: vec3<u32>, slices: f32) {
    color_lod = log2(max(cell_texels(cell, slices), 1.0));
}
#else
fn shaft_color(uv: vec2<f32>) -> vec3<f32> {
    return vec3(1.0);
}

fn prepare_cell(cell: vec3<u32>, slices: f32) {}
#endif

#if TEMPORAL
#include "froxel/history.wgsl"
@group(0) @binding(8) var<uniform> history: FroxelHistory;

// 1 to jitter across and down the cell too, 0 along its slice only (froxel.jitter_xy).
override JITTER_XY: f32 = 0.0;

fn sample_offset() -> vec3<f32> {
    return history.jitter.xyz * vec3(JITTER_XY, JITTER_XY, 1.0);
}
#else
fn sample_offset() -> vec3<f32> {
    return vec3(0.0);
}
#endif

#include "froxel/inject_common.wgsl"

@compute @workgroup_size(4, 4, 4)
fn froxel_inject_main(@builtin(global_invocation_id) id: vec3<u32>) {
    inject(id);
}
