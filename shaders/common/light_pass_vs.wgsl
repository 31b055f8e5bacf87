// The vertex stage of a full-screen pass that blends (a Render pass of three vertices): one
// triangle over the target with `@location(0) uv` in [0, 1] from the top-left corner, as
// the built-in Fullscreen stage draws it.

struct LightPassIn {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@vertex
fn light_pass_vs(@builtin(vertex_index) index: u32) -> LightPassIn {
    let uv = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    var out: LightPassIn;
    out.position = vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 1.0, 1.0);
    out.uv = uv;
    return out;
}
