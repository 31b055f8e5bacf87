// Ray marching and fix-up for a directional light without stained glass.
#include "epipolar/march_core.wgsl"
#include "epipolar/light_directional.wgsl"

fn shaft_color(uv: vec2<f32>) -> vec3<f32> {
    return vec3(1.0);
}

const SKIP_LIT: bool = true;

@compute @workgroup_size(64)
fn ray_march_directional_main(@builtin(global_invocation_id) id: vec3<u32>) {
    ray_march_plain(id.x);
}

@compute @workgroup_size(64)
fn ray_march_directional_trees_main(@builtin(global_invocation_id) id: vec3<u32>) {
    ray_march_trees(id.x);
}

@compute @workgroup_size(64)
fn fixup_directional_main(@builtin(global_invocation_id) id: vec3<u32>) {
    fixup(id.x);
}
