// Fills a 4x4 texture with one colour: the only pass of graphs/checks/line_mode.ron.

@group(0) @binding(0) var out: texture_storage_2d<rgba8unorm, write>;

@compute @workgroup_size(4, 4, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    textureStore(out, vec2<i32>(id.xy), vec4<f32>(0.25, 0.5, 0.75, 1.0));
}
