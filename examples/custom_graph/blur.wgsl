// Half-width of the kernel in texels and its standard deviation, set per pass by the graph.
override RADIUS: i32;
override SIGMA: f32;

// The unnormalised Gaussian weight of the tap `offset` texels from the centre.
fn gaussian(offset: i32) -> f32 {
    let x = f32(offset);
    return exp(-x * x / (2.0 * SIGMA * SIGMA));
}

// The normalised Gaussian average of `src` along `axis` around `p`; taps off the edge
// repeat the edge texel.
fn blur(src: texture_2d<f32>, p: vec2<u32>, axis: vec2<i32>) -> vec4<f32> {
    let last = vec2<i32>(textureDimensions(src)) - 1;
    var sum = vec4<f32>(0.0);
    var total = 0.0;
    for (var i = -RADIUS; i <= RADIUS; i++) {
        let w = gaussian(i);
        sum += w * textureLoad(src, clamp(vec2<i32>(p) + i * axis, vec2<i32>(0), last), 0);
        total += w;
    }
    return sum / total;
}
