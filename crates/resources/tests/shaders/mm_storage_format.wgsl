@group(1) @binding(0) var out_f: texture_storage_2d<rgba8unorm, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    textureStore(out_f, id.xy, vec4<f32>(1.0));
}
