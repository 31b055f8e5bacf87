@group(0) @binding(0) var layered: texture_storage_2d_array<rgba16float, write>;
@group(0) @binding(1) var<storage, read_write> marks: array<f32, 16>;

@compute @workgroup_size(8, 4, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    textureStore(layered, id.xy, id.z, vec4<f32>(f32(id.x), f32(id.y), f32(id.z), 1.0));
    if id.x < 16u && id.y == 0u && id.z == 0u {
        marks[id.x] = f32(id.x);
    }
}
