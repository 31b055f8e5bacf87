// Brute force, point light, white light.
#include "brute_force/point_common.wgsl"

fn shaft_color(uv: vec2<f32>) -> vec3<f32> {
    return vec3(1.0);
}

@compute @workgroup_size(8, 8, 1)
fn brute_force_point_main(@builtin(global_invocation_id) id: vec3<u32>) {
    run(id.xy);
}
