#include "lib/ramp.wgsl"

@group(0) @binding(0) var t1: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    textureStore(t1, id.xy, vec4<f32>(ramp(id.xy), 0.0, 0.0, 0.0));
}
