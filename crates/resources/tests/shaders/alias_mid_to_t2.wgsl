@group(0) @binding(0) var mid: texture_2d<f32>;
@group(0) @binding(1) var t2: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let v = textureLoad(mid, id.xy, 0).x;
    textureStore(t2, id.xy, vec4<f32>(v * 2.0, 0.0, 0.0, 0.0));
}
