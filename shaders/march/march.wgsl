// Fixed-step march with white light, at full and at half resolution.
#include "common/scene_types.wgsl"

fn shaft_color(uv: vec2<f32>) -> vec3<f32> {
    return vec3(1.0);
}

#include "march/march_common.wgsl"

@compute @workgroup_size(8, 8, 1)
fn march_full_main(@builtin(global_invocation_id) id: vec3<u32>) {
    march_full(id.xy);
}

@compute @workgroup_size(8, 8, 1)
fn march_half_main(@builtin(global_invocation_id) id: vec3<u32>) {
    march_half_res(id.xy);
}
