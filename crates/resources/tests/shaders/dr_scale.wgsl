// scaled = (x + 10 y) * SCALE + OFFSET.
override SCALE: f32;
override OFFSET: u32 = 7u;

@group(0) @binding(0) var scaled: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 2, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(scaled);
    if (id.x >= size.x || id.y >= size.y) {
        return;
    }
    let v = f32(id.x + 10u * id.y) * SCALE + f32(OFFSET);
    textureStore(scaled, id.xy, vec4<f32>(v, 0.0, 0.0, 0.0));
}
