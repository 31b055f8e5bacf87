@group(0) @binding(0) var depth_src: texture_depth_2d;
@group(0) @binding(1) var shadow_compare: sampler;
@group(1) @binding(0) var out_h: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    var v = 0.0;
    v = textureSampleLevel(depth_src, shadow_compare, vec2<f32>(0.5), 0);
    textureStore(out_h, id.xy, vec4<f32>(v, 0.0, 0.0, 0.0));
}
