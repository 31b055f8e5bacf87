
@group(1) @binding(0) var out_m: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    var v = 0.0;

    textureStore(out_m, id.xy, vec4<f32>(v, 0.0, 0.0, 0.0));
}
