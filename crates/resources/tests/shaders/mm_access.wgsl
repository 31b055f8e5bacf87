@group(0) @binding(0) var src: texture_2d<f32>;
@group(1) @binding(0) var out_c: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    var v = 0.0;
    v = textureLoad(src, id.xy, 0).x;
    textureStore(out_c, id.xy, vec4<f32>(v, 0.0, 0.0, 0.0));
}
