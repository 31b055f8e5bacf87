// One triangle over the whole target; `add` writes its light block's value (blended onto the
// target by the pass), `zero` nothing but zero.
struct Light {
    value: vec4<f32>,
}

@group(0) @binding(0) var<uniform> light: Light;

@vertex
fn vs(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    var corners = array<vec2<f32>, 3>(vec2<f32>(-1.0, -1.0), vec2<f32>(3.0, -1.0), vec2<f32>(-1.0, 3.0));
    return vec4<f32>(corners[index], 0.0, 1.0);
}

@fragment
fn zero() -> @location(0) vec4<f32> {
    return vec4<f32>(0.0);
}

@fragment
fn add() -> @location(0) vec4<f32> {
    return light.value;
}
