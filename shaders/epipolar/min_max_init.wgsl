// First min/max tree level: one thread per node (x < R/2) of a slice (y). A node bounds the
// clearance 1 - depth of the eight depths that the 2x2 PCF footprints of its two samples
// gather, min rounded down and max rounded up to the next f16: perspective depth crowds
// below 1, where f16 steps are 2^-11 (a metre at 15 m with a 0.1 m near plane), while f16
// keeps 11 significant bits of the clearance. The PCF (`shadow_compare`) reads an opaque-white border
// (depth 1) outside the map where gather clamps to the edge, so a footprint reaching outside
// also counts depth 1. Rule: min_max_tree.rs, f16_bounds.rs.
#include "epipolar/common.wgsl"
#include "epipolar/f16_bounds.wgsl"

@group(0) @binding(3) var slice_uv: texture_2d<f32>;
@group(0) @binding(4) var shadow_map: texture_depth_2d;
@group(0) @binding(5) var point_clamp: sampler;
@group(0) @binding(6) var min_max_tree_a: texture_storage_2d<r32uint, write>;

@compute @workgroup_size(64, 1)
fn min_max_init_main(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.x >= epipolar.tree.x / 2u || id.y >= epipolar.counts.x {
        return;
    }
    let s = textureLoad(slice_uv, vec2(id.y, 0u), 0);
    let uv0 = s.xy + s.zw * f32(2u * id.x);
    let uv1 = s.xy + s.zw * f32(2u * id.x + 1u);
    let a = textureGather(shadow_map, point_clamp, uv0);
    let b = textureGather(shadow_map, point_clamp, uv1);
    let size = f32(textureDimensions(shadow_map).x);
    let outside = footprint_outside(uv0, size) || footprint_outside(uv1, size);
    textureStore(min_max_tree_a, id.xy, vec4(node_bounds(a, b, outside)));
}
