// One level of the light colour's mip chain (graphs/frame.ron): each texel the mean of the
// 2x2 texels of the level above, so a froxel cell spanning many shadow-map texels reads the
// glass's mean colour over its footprint instead of one point of its pattern.
@group(0) @binding(0) var finer: texture_2d<f32>;
@group(0) @binding(1) var coarser: texture_storage_2d<rgba8unorm, write>;

@compute @workgroup_size(8, 8, 1)
fn light_color_mip_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(coarser);
    if any(id.xy >= size) {
        return;
    }
    // An odd-sized level's last texel repeats the edge.
    let last = vec2<i32>(textureDimensions(finer)) - 1;
    let corner = vec2<i32>(id.xy * 2u);
    var sum = vec4(0.0);
    for (var i = 0; i < 4; i++) {
        sum += textureLoad(finer, min(corner + vec2(i & 1, i >> 1), last), 0);
    }
    textureStore(coarser, id.xy, sum * 0.25);
}
