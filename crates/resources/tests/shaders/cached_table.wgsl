// table = (x + 10 y) * scale + offset, from the uniform alone.
struct Shade {
    scale: f32,
    offset: f32,
    _pad: vec2<f32>,
}

@group(0) @binding(0) var<uniform> shade: Shade;
@group(0) @binding(1) var table: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 2)
fn table_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let v = f32(id.x + 10u * id.y) * shade.scale + shade.offset;
    textureStore(table, id.xy, vec4(v));
}
