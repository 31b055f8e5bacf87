@group(0) @binding(0) var t1: texture_2d<f32>;
@group(0) @binding(1) var mid: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let v = textureLoad(t1, id.xy, 0).x;
    textureStore(mid, id.xy, vec4<f32>(v + 10.0, 0.0, 0.0, 0.0));
}
