// First min/max tree level of every marched cascade (epipolar_outdoor.ron): one thread per
// node (x < R/2) of slice y in layer z = cascade - first, straight into the tree that the
// coarser levels are then built in, in place. A node bounds the clearance 1 - depth of the
// eight depths the 2x2 PCF footprints of its two samples gather from the cascade's layer,
// as min_max_init.wgsl bounds the single map's; the cascade's slice origin and one-texel
// step come from slice_uv_cascades.wgsl.
#include "epipolar/common.wgsl"
#include "epipolar/f16_bounds.wgsl"
#include "common/cascades_types.wgsl"

@group(0) @binding(3) var slice_uv_cascades: texture_2d<f32>;
@group(0) @binding(4) var cascade_shadow: texture_depth_2d_array;
@group(0) @binding(5) var point_clamp: sampler;
@group(0) @binding(6) var min_max_tree_b: texture_storage_2d_array<r32uint, write>;
@group(0) @binding(7) var<uniform> cascades: Cascades;

@compute @workgroup_size(64, 1)
fn min_max_init_cascades_main(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.x >= epipolar.tree.x / 2u || id.y >= epipolar.counts.x
        || id.z >= textureNumLayers(min_max_tree_b) {
        return;
    }
    let cascade = cascades.counts.y + id.z;
    let s = textureLoad(slice_uv_cascades, id.yz, 0);
    let uv0 = s.xy + s.zw * f32(2u * id.x);
    let uv1 = s.xy + s.zw * f32(2u * id.x + 1u);
    let a = textureGather(cascade_shadow, point_clamp, uv0, cascade);
    let b = textureGather(cascade_shadow, point_clamp, uv1, cascade);
    let size = f32(textureDimensions(cascade_shadow).x);
    let outside = footprint_outside(uv0, size) || footprint_outside(uv1, size);
    textureStore(min_max_tree_b, id.xy, id.z, vec4(node_bounds(a, b, outside)));
}
