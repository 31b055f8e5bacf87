// target = sum, texel for texel.
@group(0) @binding(0) var sum: texture_2d<f32>;

@fragment
fn main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    return vec4(textureLoad(sum, vec2<u32>(position.xy), 0).x, 0.0, 0.0, 1.0);
}
