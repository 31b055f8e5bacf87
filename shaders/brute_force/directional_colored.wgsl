// Brute force, directional light through stained glass (the light-colour texture).
#include "brute_force/directional_common.wgsl"

fn shaft_color(uv: vec2<f32>) -> vec3<f32> {
    return textureSampleLevel(light_color, linear_clamp, uv, 0.0).xyz;
}

@compute @workgroup_size(8, 8, 1)
fn brute_force_directional_colored_main(@builtin(global_invocation_id) id: vec3<u32>) {
    run(id.xy);
}
