// Draws the frame's final image over the whole target: one triangle covering the screen,
// one texel per pixel (the target has the image's size). The image is an sRGB texture, so
// sampling it gives linear values; an sRGB target encodes them again on write, a linear
// target gets them encoded here.

@group(0) @binding(0) var image: texture_2d<f32>;

struct Varyings {
    @builtin(position) position: vec4<f32>,
}

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> Varyings {
    let uv = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    return Varyings(vec4<f32>(uv * 2.0 - 1.0, 0.0, 1.0));
}

fn texel(position: vec4<f32>) -> vec4<f32> {
    let size = vec2<i32>(textureDimensions(image));
    let at = clamp(vec2<i32>(position.xy), vec2<i32>(0), size - 1);
    return vec4<f32>(textureLoad(image, at, 0).rgb, 1.0);
}

fn encode_srgb(linear: vec3<f32>) -> vec3<f32> {
    let low = linear * 12.92;
    let high = 1.055 * pow(linear, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, linear <= vec3<f32>(0.0031308));
}

@fragment
fn fs_srgb_target(in: Varyings) -> @location(0) vec4<f32> {
    return texel(in.position);
}

@fragment
fn fs_linear_target(in: Varyings) -> @location(0) vec4<f32> {
    let c = texel(in.position);
    return vec4<f32>(encode_srgb(clamp(c.rgb, vec3<f32>(0.0), vec3<f32>(1.0))), 1.0);
}
