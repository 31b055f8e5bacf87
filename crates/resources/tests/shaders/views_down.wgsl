@group(0) @binding(0) var finer: texture_2d<f32>;
@group(0) @binding(1) var coarser: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    if any(id.xy >= textureDimensions(coarser)) {
        return;
    }
    // Level 0 of the view is the mip above the one written.
    let p = id.xy * 2u;
    let a = max(textureLoad(finer, p, 0).x, textureLoad(finer, p + vec2(1u, 0u), 0).x);
    let b = max(textureLoad(finer, p + vec2(0u, 1u), 0).x, textureLoad(finer, p + 1u, 0).x);
    textureStore(coarser, id.xy, vec4(max(a, b), 0.0, 0.0, 1.0));
}
