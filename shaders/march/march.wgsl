// Fixed-step march at full and at half resolution; the pass's define COLORED picks the
// stained glass (the light-colour texture) or white light and SHADOWED whether a shadow map is
// read (a scene with nothing to shadow has none), so each binds only what it reads.
#include "common/scene_types.wgsl"

#if COLORED
@group(0) @binding(9) var light_color: texture_2d<f32>;
@group(0) @binding(10) var linear_clamp: sampler;
#endif
#include "common/shaft_color.wgsl"

#include "march/march_common.wgsl"

@compute @workgroup_size(8, 8, 1)
fn march_full_main(@builtin(global_invocation_id) id: vec3<u32>) {
    march_full(id.xy);
}

@compute @workgroup_size(8, 8, 1)
fn march_half_main(@builtin(global_invocation_id) id: vec3<u32>) {
    march_half_res(id.xy);
}
