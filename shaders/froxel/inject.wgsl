// Light injection; the pass's define COLORED picks the stained glass (the light-colour
// texture tints each cell's light) or white light, so each binds only what it reads.
#include "common/scene_types.wgsl"

#if COLORED
@group(0) @binding(6) var light_color: texture_2d<f32>;
@group(0) @binding(7) var linear_clamp: sampler;

fn shaft_color(uv: vec2<f32>) -> vec3<f32> {
    return textureSampleLevel(light_color, linear_clamp, uv, 0.0).xyz;
}
#else
fn shaft_color(uv: vec2<f32>) -> vec3<f32> {
    return vec3(1.0);
}
#endif

#include "froxel/inject_common.wgsl"

@compute @workgroup_size(4, 4, 4)
fn froxel_inject_main(@builtin(global_invocation_id) id: vec3<u32>) {
    inject(id);
}
