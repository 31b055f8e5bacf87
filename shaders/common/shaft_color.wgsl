// The light's colour at shadow-map position uv: with the pass's define COLORED the stained
// glass (the including shader declares `light_color` and `linear_clamp`, at its own binding
// numbers), otherwise white light.
#if COLORED
fn shaft_color(uv: vec2<f32>) -> vec3<f32> {
    return textureSampleLevel(light_color, linear_clamp, uv, 0.0).xyz;
}
#else
fn shaft_color(uv: vec2<f32>) -> vec3<f32> {
    return vec3(1.0);
}
#endif
