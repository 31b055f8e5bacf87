// Coarser min/max levels: one workgroup per slice reads level 1 from min_max_tree_a and
// builds levels 2..=log2(max_step) in workgroup memory (ping-pong between two arrays),
// writing them to min_max_tree_b at x-offset R * (1 - 2^(1-l)), and copies level 1 to its
// offset 0: the ray march then reads one texture whatever the level (one load per step, no
// divergent branch between two textures). The alternatives, one pass per level:
// min_max_level_fragment.wgsl and min_max_level_compute.wgsl.
#include "epipolar/common.wgsl"
#include "epipolar/min_max_node.wgsl"

@group(0) @binding(3) var min_max_tree_a: texture_2d<u32>;
@group(0) @binding(4) var min_max_tree_b: texture_storage_2d<r32uint, write>;

const LEVEL_THREADS: u32 = 256u;
// R up to 8192: level 2 holds R / 4 nodes, level 3 R / 8.
const MAX_RESOLUTION: u32 = 8192u;

var<workgroup> even_level: array<u32, 2048>;
var<workgroup> odd_level: array<u32, 1024>;

@compute @workgroup_size(LEVEL_THREADS)
fn min_max_levels_main(
    @builtin(workgroup_id) group: vec3<u32>,
    @builtin(local_invocation_index) thread: u32,
) {
    let slice = group.x;
    let r = min(epipolar.tree.x, MAX_RESOLUTION);
    let levels = firstTrailingBit(max(epipolar.tree.y, 2u));
    if slice >= epipolar.counts.x {
        return;
    }
    if levels >= 2u {
        for (var i = thread; i < r / 4u; i += LEVEL_THREADS) {
            let a = textureLoad(min_max_tree_a, vec2(2u * i, slice), 0).x;
            let b = textureLoad(min_max_tree_a, vec2(2u * i + 1u, slice), 0).x;
            // Level 1 too, at offset 0, so that the march reads every level from tree b.
            textureStore(min_max_tree_b, vec2(2u * i, slice), vec4(a));
            textureStore(min_max_tree_b, vec2(2u * i + 1u, slice), vec4(b));
            let node = combine(a, b);
            even_level[i] = node;
            textureStore(min_max_tree_b, vec2(level_offset(r, 2u) + i, slice), vec4(node));
        }
    }
    workgroupBarrier();
    for (var level = 3u; level <= levels; level++) {
        let offset = level_offset(r, level);
        for (var i = thread; i < (r >> level); i += LEVEL_THREADS) {
            var node: u32;
            if level % 2u == 1u {
                node = combine(even_level[2u * i], even_level[2u * i + 1u]);
                odd_level[i] = node;
            } else {
                node = combine(odd_level[2u * i], odd_level[2u * i + 1u]);
                even_level[i] = node;
            }
            textureStore(min_max_tree_b, vec2(offset + i, slice), vec4(node));
        }
        workgroupBarrier();
    }
}
