struct Blk2 { v: array<vec4<f32>, 2> }
@group(0) @binding(0) var<uniform> blk2: Blk2;
@group(1) @binding(0) var out_cb: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    textureStore(out_cb, id.xy, vec4<f32>(blk2.v[0].x, 0.0, 0.0, 0.0));
}
