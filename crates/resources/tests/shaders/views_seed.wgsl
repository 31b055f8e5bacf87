@group(0) @binding(0) var pyr: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    // A value unique to each texel, so a level's maxima say which texels were read.
    textureStore(pyr, id.xy, vec4(f32((id.x * 7u + id.y * 31u) % 97u), 0.0, 0.0, 1.0));
}
