// Ray marching and fix-up for a point light without stained glass.
#include "epipolar/march_core.wgsl"
#include "epipolar/light_point.wgsl"

fn shaft_color(uv: vec2<f32>) -> vec3<f32> {
    return vec3(1.0);
}

const SKIP_LIT: bool = true;

@compute @workgroup_size(64)
fn ray_march_point_main(@builtin(global_invocation_id) id: vec3<u32>) {
    ray_march_plain(id.x);
}

@compute @workgroup_size(64)
fn ray_march_point_trees_main(@builtin(global_invocation_id) id: vec3<u32>) {
    ray_march_trees(id.x);
}

@compute @workgroup_size(64, 1)
fn ray_march_point_trees_masked_main(@builtin(global_invocation_id) id: vec3<u32>) {
    ray_march_trees_masked(id.xy);
}

@compute @workgroup_size(64)
fn fixup_point_main(@builtin(global_invocation_id) id: vec3<u32>) {
    fixup(id.x);
}
