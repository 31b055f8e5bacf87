// a = 1000 + x + 100 y.
@group(0) @binding(0) var a: texture_storage_2d<r32uint, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(a);
    if (id.x >= size.x || id.y >= size.y) {
        return;
    }
    textureStore(a, id.xy, vec4<u32>(1000u + id.x + 100u * id.y, 0u, 0u, 0u));
}
