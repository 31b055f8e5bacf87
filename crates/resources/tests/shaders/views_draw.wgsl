@fragment
fn main(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {
    // Pixel centres of mip 1 (4x4), so the view's size is what the draw covers.
    return vec4(floor(p.x) + 10.0 * floor(p.y) + 0.5, 0.0, 0.0, 1.0);
}
