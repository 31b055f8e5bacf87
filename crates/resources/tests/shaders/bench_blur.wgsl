#include "bench_frame.wgsl"

@group(0) @binding(1) var src: texture_2d<f32>;
@group(0) @binding(2) var tmp: texture_storage_2d<rgba16float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = vec2<i32>(textureDimensions(src));
    let p = vec2<i32>(id.xy);
    if (any(p >= size)) {
        return;
    }
    let l = textureLoad(src, clamp(p - vec2<i32>(1, 0), vec2<i32>(0), size - 1), 0);
    let r = textureLoad(src, clamp(p + vec2<i32>(1, 0), vec2<i32>(0), size - 1), 0);
    textureStore(tmp, id.xy, (l + r) * 0.5 * frame.gain);
}
