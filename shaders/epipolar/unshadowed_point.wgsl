// The unshadowed scattering of a point or spot light: one point-light table lookup per end of
// the lit interval.
#include "epipolar/unshadowed_core.wgsl"
#include "epipolar/light_point.wgsl"

@compute @workgroup_size(8, 8)
fn unshadowed_point_main(@builtin(global_invocation_id) id: vec3<u32>) {
    unshadowed_pixel(id.xy);
}
