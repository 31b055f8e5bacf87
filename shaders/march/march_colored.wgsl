// Fixed-step march through stained glass (the light-colour texture), at full and at half
// resolution.
#include "common/scene_types.wgsl"

@group(0) @binding(9) var light_color: texture_2d<f32>;
@group(0) @binding(10) var linear_clamp: sampler;

fn shaft_color(uv: vec2<f32>) -> vec3<f32> {
    return textureSampleLevel(light_color, linear_clamp, uv, 0.0).xyz;
}

#include "march/march_common.wgsl"

@compute @workgroup_size(8, 8, 1)
fn march_full_colored_main(@builtin(global_invocation_id) id: vec3<u32>) {
    march_full(id.xy);
}

@compute @workgroup_size(8, 8, 1)
fn march_half_colored_main(@builtin(global_invocation_id) id: vec3<u32>) {
    march_half_res(id.xy);
}
