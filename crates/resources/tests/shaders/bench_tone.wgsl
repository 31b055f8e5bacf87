#include "bench_frame.wgsl"

@group(0) @binding(1) var tmp: texture_2d<f32>;

@fragment
fn main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let c = textureLoad(tmp, vec2<u32>(position.xy), 0);
    return c * frame.gain / (1.0 + c);
}
