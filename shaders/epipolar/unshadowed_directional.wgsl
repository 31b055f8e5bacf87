// The unshadowed scattering of a directional light: the closed form over the whole ray.
#include "epipolar/unshadowed_core.wgsl"
#include "epipolar/light_directional.wgsl"

@compute @workgroup_size(8, 8)
fn unshadowed_directional_main(@builtin(global_invocation_id) id: vec3<u32>) {
    unshadowed_pixel(id.xy);
}
