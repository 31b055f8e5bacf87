// a (16x8) = 1000 + x + 100 y, b (32x8) = 20000 + x + 100 y, in one dispatch over b.
@group(0) @binding(0) var a: texture_storage_2d<r32uint, write>;
@group(0) @binding(1) var b: texture_storage_2d<r32uint, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size_a = textureDimensions(a);
    if (id.x < size_a.x && id.y < size_a.y) {
        textureStore(a, id.xy, vec4<u32>(1000u + id.x + 100u * id.y, 0u, 0u, 0u));
    }
    let size_b = textureDimensions(b);
    if (id.x < size_b.x && id.y < size_b.y) {
        textureStore(b, id.xy, vec4<u32>(20000u + id.x + 100u * id.y, 0u, 0u, 0u));
    }
}
