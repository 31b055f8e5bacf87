// Both viewport targets start as 5000 + x + 16 y.
@group(0) @binding(0) var vp_full: texture_storage_2d<r32uint, write>;
@group(0) @binding(1) var vp_quad: texture_storage_2d<r32uint, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(vp_full);
    if (id.x >= size.x || id.y >= size.y) {
        return;
    }
    let v = vec4<u32>(5000u + id.x + 16u * id.y, 0u, 0u, 0u);
    textureStore(vp_full, id.xy, v);
    textureStore(vp_quad, id.xy, v);
}
