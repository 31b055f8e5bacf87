// One coarser min/max level by a compute dispatch (graphs/min_max_levels.ron, minmax_build 2):
// one thread per node of level LEVEL (x) and slice (y), reading level LEVEL - 1 from the same
// texture; dispatches are ordered, so the level below is complete. Rows and layers are the
// texture's: a slice a row (epipolar.ron, one layer), a marched cascade a layer
// (epipolar_outdoor.ron, thread z).
#include "epipolar/common.wgsl"
#include "epipolar/min_max_node.wgsl"

override LEVEL: u32;

@group(0) @binding(3) var min_max_tree_b: texture_storage_2d_array<r32uint, read_write>;

@compute @workgroup_size(64, 1)
fn min_max_level_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let r = epipolar.tree.x;
    if id.x >= (r >> LEVEL) || id.y >= textureDimensions(min_max_tree_b).y
        || id.z >= textureNumLayers(min_max_tree_b) {
        return;
    }
    let x = level_offset(r, LEVEL - 1u) + 2u * id.x;
    let a = textureLoad(min_max_tree_b, vec2(x, id.y), id.z).x;
    let b = textureLoad(min_max_tree_b, vec2(x + 1u, id.y), id.z).x;
    textureStore(min_max_tree_b, vec2(level_offset(r, LEVEL) + id.x, id.y), id.z, vec4(combine(a, b)));
}
