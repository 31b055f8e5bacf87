@group(0) @binding(0) var slice: texture_storage_2d<r32float, write>;

override LAYER: f32 = 0.0;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    textureStore(slice, id.xy, vec4(LAYER * 1000.0 + f32(id.x + 10u * id.y), 0.0, 0.0, 1.0));
}
