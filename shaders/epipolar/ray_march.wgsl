// Ray marching and fix-up of epipolar samples for every light and glass permutation: the
// pass's defines POINT_LIGHT (point and spot lights, through the point-light table; otherwise
// the sun's closed form) and COLORED (stained glass, through the light-colour texture) pick
// the pieces march_core.wgsl leaves to its includer, so each permutation binds only what it
// reads.
#include "epipolar/march_core.wgsl"
#if POINT_LIGHT
#include "epipolar/light_point.wgsl"
#else
#include "epipolar/light_directional.wgsl"
#endif

#include "common/shaft_color.wgsl"

#if COLORED
// Lit sections must be walked at the fine step to pick up the glass colour.
const SKIP_LIT: bool = false;
#else
const SKIP_LIT: bool = true;
#endif

@compute @workgroup_size(64)
fn ray_march_main(@builtin(global_invocation_id) id: vec3<u32>) {
    ray_march_plain(id.x);
}

@compute @workgroup_size(64)
fn ray_march_trees_main(@builtin(global_invocation_id) id: vec3<u32>) {
    ray_march_trees(id.x);
}

@compute @workgroup_size(64, 1)
fn ray_march_trees_masked_main(@builtin(global_invocation_id) id: vec3<u32>) {
    ray_march_trees_masked(id.xy);
}

@compute @workgroup_size(64)
fn fixup_main(@builtin(global_invocation_id) id: vec3<u32>) {
    fixup(id.x);
}
