// Light injection with white light.
#include "common/scene_types.wgsl"

fn shaft_color(uv: vec2<f32>) -> vec3<f32> {
    return vec3(1.0);
}

#include "froxel/inject_common.wgsl"

@compute @workgroup_size(4, 4, 4)
fn froxel_inject_main(@builtin(global_invocation_id) id: vec3<u32>) {
    inject(id);
}
