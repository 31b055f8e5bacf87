@group(0) @binding(0) var host_in: texture_2d<f32>;
@group(0) @binding(1) var<storage, read> host_buf: array<f32, 16>;
@group(0) @binding(2) var out: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let v = textureLoad(host_in, id.xy, 0).x + host_buf[id.x];
    textureStore(out, id.xy, vec4<f32>(v, 0.0, 0.0, 0.0));
}
