struct Shade {
    scale: f32,
    offset: f32,
    _pad: vec2<f32>,
}

@group(0) @binding(0) var<uniform> shade: Shade;
@group(0) @binding(1) var ramp_tex: texture_2d<f32>;

@fragment
fn main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let p = vec2<u32>(position.xy);
    let v = textureLoad(ramp_tex, p, 0).x;
    return vec4<f32>(v * shade.scale + shade.offset, position.x, position.y, 1.0);
}
