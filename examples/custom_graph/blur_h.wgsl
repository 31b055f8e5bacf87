#include "blur.wgsl"

@group(0) @binding(0) var bright: texture_2d<f32>;
@group(0) @binding(1) var blurred_h: texture_storage_2d<rgba16float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    if (all(id.xy < textureDimensions(bright))) {
        textureStore(blurred_h, id.xy, blur(bright, id.xy, vec2<i32>(1, 0)));
    }
}
