// Ray marching and fix-up for a directional light through stained glass (light-colour texture).
#include "epipolar/march_core.wgsl"
#include "epipolar/light_directional.wgsl"

fn shaft_color(uv: vec2<f32>) -> vec3<f32> {
    return textureSampleLevel(light_color, linear_clamp, uv, 0.0).xyz;
}

// Lit sections must be walked at the fine step to pick up the glass colour.
const SKIP_LIT: bool = false;

@compute @workgroup_size(64)
fn ray_march_directional_colored_main(@builtin(global_invocation_id) id: vec3<u32>) {
    ray_march_plain(id.x);
}

@compute @workgroup_size(64)
fn ray_march_directional_trees_colored_main(@builtin(global_invocation_id) id: vec3<u32>) {
    ray_march_trees(id.x);
}

@compute @workgroup_size(64)
fn fixup_directional_colored_main(@builtin(global_invocation_id) id: vec3<u32>) {
    fixup(id.x);
}
