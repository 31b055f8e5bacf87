// The test pattern: unique, exactly representable per texel.
fn ramp(p: vec2<u32>) -> f32 {
    return f32(p.x) + 100.0 * f32(p.y);
}
