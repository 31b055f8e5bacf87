#include "bench_frame.wgsl"

@fragment
fn main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(uv, frame.time, 1.0);
}
