@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var my_sampler: sampler;
@group(1) @binding(0) var out_i: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    var v = 0.0;
    v = textureSampleLevel(src, my_sampler, vec2<f32>(0.5), 0.0).x;
    textureStore(out_i, id.xy, vec4<f32>(v, 0.0, 0.0, 0.0));
}
