@group(0) @binding(0) var<storage, read_write> small: array<vec4<f32>, 4>;
@group(1) @binding(0) var out_k: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    var v = 0.0;
    small[0] = vec4<f32>(1.0);
    textureStore(out_k, id.xy, vec4<f32>(v, 0.0, 0.0, 0.0));
}
