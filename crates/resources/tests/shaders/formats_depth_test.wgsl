// Drawn at the far plane with LessEqual: only where nothing nearer was drawn.
@fragment
fn main() -> @location(0) vec4<f32> {
    return vec4<f32>(1.0, 1.0, 1.0, 1.0);
}
