// An `override` without a default that its pass must set.
override SCALE: f32;

@group(0) @binding(0) var unset_out: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 2, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    textureStore(unset_out, id.xy, vec4<f32>(SCALE, 0.0, 0.0, 0.0));
}
