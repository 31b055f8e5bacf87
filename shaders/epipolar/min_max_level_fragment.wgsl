// One coarser min/max level by a fragment pass (graphs/min_max_levels.ron, minmax_build 1):
// drawn into level LEVEL's rectangle of one tree texture (the viewport: x from its offset,
// R / 2^LEVEL wide, every slice) from level LEVEL - 1 in the other, since a fragment cannot
// read its own target. Even levels read tree a, odd levels tree b.
#include "epipolar/common.wgsl"
#include "epipolar/min_max_node.wgsl"

override LEVEL: u32;

@group(0) @binding(3) var min_max_tree_a: texture_2d<u32>;
@group(0) @binding(4) var min_max_tree_b: texture_2d<u32>;

// The node this fragment writes, from its two children in level LEVEL - 1 of `source`.
fn node_from(source: texture_2d<u32>, position: vec4<f32>) -> vec4<u32> {
    let r = epipolar.tree.x;
    let node = u32(position.x) - level_offset(r, LEVEL);
    let at = vec2(level_offset(r, LEVEL - 1u) + 2u * node, u32(position.y));
    let a = textureLoad(source, at, 0).x;
    let b = textureLoad(source, at + vec2(1u, 0u), 0).x;
    return vec4(combine(a, b), 0u, 0u, 0u);
}

// One entry per source texture: bindings follow the WGSL global's name.
@fragment
fn min_max_level_from_a_fs(@builtin(position) position: vec4<f32>) -> @location(0) vec4<u32> {
    return node_from(min_max_tree_a, position);
}

@fragment
fn min_max_level_from_b_fs(@builtin(position) position: vec4<f32>) -> @location(0) vec4<u32> {
    return node_from(min_max_tree_b, position);
}
