// second = table * tint.scale + tint.offset: a table built from another table.
struct Shade {
    scale: f32,
    offset: f32,
    _pad: vec2<f32>,
}

@group(0) @binding(0) var<uniform> tint: Shade;
@group(0) @binding(1) var table: texture_2d<f32>;
@group(0) @binding(2) var second: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 2)
fn second_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let v = textureLoad(table, id.xy, 0).x * tint.scale + tint.offset;
    textureStore(second, id.xy, vec4(v));
}
