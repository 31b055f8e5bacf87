@group(1) @binding(0) var out_g: texture_storage_2d<r32float, read_write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let v = textureLoad(out_g, id.xy).x;
    textureStore(out_g, id.xy, vec4<f32>(v + 1.0, 0.0, 0.0, 0.0));
}
