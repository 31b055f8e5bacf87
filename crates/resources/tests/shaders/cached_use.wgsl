// out = table + 0.5, every frame.
@group(0) @binding(0) var table: texture_2d<f32>;
@group(0) @binding(1) var out: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 2)
fn use_main(@builtin(global_invocation_id) id: vec3<u32>) {
    textureStore(out, id.xy, vec4(textureLoad(table, id.xy, 0).x + 0.5));
}
