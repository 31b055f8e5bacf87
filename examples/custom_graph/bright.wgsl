#include "settings.wgsl"

@group(0) @binding(1) var scene: texture_2d<f32>;
@group(0) @binding(2) var bright: texture_storage_2d<rgba16float, write>;

// Keeps the light above the threshold: the part that spills into the bloom.
@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    if (any(id.xy >= textureDimensions(scene))) {
        return;
    }
    let excess = max(textureLoad(scene, id.xy, 0).rgb - settings.threshold, vec3<f32>(0.0));
    textureStore(bright, id.xy, vec4<f32>(excess, 1.0));
}
