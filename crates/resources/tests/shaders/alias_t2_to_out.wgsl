@group(0) @binding(0) var t2: texture_2d<f32>;
@group(0) @binding(1) var out: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let v = textureLoad(t2, id.xy, 0).x;
    textureStore(out, id.xy, vec4<f32>(v + 1.0, 0.0, 0.0, 0.0));
}
