// A ray's span over the texels k of its slice's line in a shadow map (origin + k * step in
// UV, slice_uv.wgsl and slice_uv_cascades.wgsl write the lines): k_a, k_b at the ends of the
// ray's piece in the map (march_core.wgsl, outdoor_march.wgsl). `valid` is false when the
// slice has no step or the span is empty.
struct SliceSpan {
    valid: bool,
    origin: vec2<f32>,
    dir: vec2<f32>,
    k_a: f32,
    k_b: f32,
}

// The span of the piece from uv_a to uv_b along `line` (origin.xy, one-texel step.zw).
fn span_along(line: vec4<f32>, uv_a: vec2<f32>, uv_b: vec2<f32>) -> SliceSpan {
    var span = SliceSpan(false, line.xy, line.zw, 0.0, 0.0);
    let dd = dot(span.dir, span.dir);
    if dd == 0.0 {
        return span;
    }
    span.k_a = dot(uv_a - span.origin, span.dir) / dd;
    span.k_b = dot(uv_b - span.origin, span.dir) / dd;
    span.valid = span.k_b > span.k_a;
    return span;
}
