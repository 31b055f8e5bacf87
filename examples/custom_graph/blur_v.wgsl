#include "blur.wgsl"

@group(0) @binding(0) var blurred_h: texture_2d<f32>;
@group(0) @binding(1) var bloom: texture_storage_2d<rgba16float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    if (all(id.xy < textureDimensions(blurred_h))) {
        textureStore(bloom, id.xy, blur(blurred_h, id.xy, vec2<i32>(0, 1)));
    }
}
