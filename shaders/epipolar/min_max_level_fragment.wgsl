// One coarser min/max level by a fragment pass (graphs/min_max_levels.ron, minmax_build 1):
// drawn into level LEVEL's rectangle of one tree texture (the viewport: x from its offset,
// R / 2^LEVEL wide, every slice) from level LEVEL - 1 in the other, since a fragment cannot
// read its own target. Even levels read tree a, odd levels tree b.
#include "epipolar/common.wgsl"
#include "epipolar/min_max_node.wgsl"

override LEVEL: u32;

@group(0) @binding(3) var min_max_tree_a: texture_2d<u32>;
@group(0) @binding(4) var min_max_tree_b: texture_2d<u32>;

// The left child, in level LEVEL - 1, of the node this fragment writes.
fn left_child(position: vec4<f32>) -> vec2<u32> {
    let r = epipolar.tree.x;
    let node = u32(position.x) - level_offset(r, LEVEL);
    return vec2(level_offset(r, LEVEL - 1u) + 2u * node, u32(position.y));
}

@fragment
fn min_max_level_from_a_fs(@builtin(position) position: vec4<f32>) -> @location(0) vec4<u32> {
    let at = left_child(position);
    let a = textureLoad(min_max_tree_a, at, 0).x;
    let b = textureLoad(min_max_tree_a, at + vec2(1u, 0u), 0).x;
    return vec4(combine(a, b), 0u, 0u, 0u);
}

@fragment
fn min_max_level_from_b_fs(@builtin(position) position: vec4<f32>) -> @location(0) vec4<u32> {
    let at = left_child(position);
    let a = textureLoad(min_max_tree_b, at, 0).x;
    let b = textureLoad(min_max_tree_b, at + vec2(1u, 0u), 0).x;
    return vec4(combine(a, b), 0u, 0u, 0u);
}
