// Writes the texel's own coordinates: x + 100 y.
@fragment
fn main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<u32> {
    return vec4<u32>(u32(position.x) + 100u * u32(position.y), 0u, 0u, 0u);
}
