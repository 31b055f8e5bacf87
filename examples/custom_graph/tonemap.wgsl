#include "settings.wgsl"

@group(0) @binding(1) var scene: texture_2d<f32>;
@group(0) @binding(2) var bloom: texture_2d<f32>;

// Scene plus bloom, exposed and Reinhard-mapped per channel; the sRGB target encodes it.
@fragment
fn main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let p = vec2<u32>(position.xy);
    let hdr = textureLoad(scene, p, 0).rgb + settings.strength * textureLoad(bloom, p, 0).rgb;
    let y = hdr * settings.exposure;
    return vec4<f32>(y / (1.0 + y), 1.0);
}
