// sum = host_in + host_buf[x] + table(x % 8, y % 2) + ramp_tex: every input of the loop graph
// in one texel.
@group(0) @binding(0) var host_in: texture_2d<f32>;
@group(0) @binding(1) var<storage, read> host_buf: array<f32, 16>;
@group(0) @binding(2) var table: texture_2d<f32>;
@group(0) @binding(3) var ramp_tex: texture_2d<f32>;
@group(0) @binding(4) var sum: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let t = textureLoad(table, vec2(id.x % 8u, id.y % 2u), 0).x;
    let v = textureLoad(host_in, id.xy, 0).x + host_buf[id.x] + t + textureLoad(ramp_tex, id.xy, 0).x;
    textureStore(sum, id.xy, vec4(v, 0.0, 0.0, 0.0));
}
