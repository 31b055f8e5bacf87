// Point and spot lights: G(h, a) from the point-light table, scaled by the intensity.
#include "brute_force.wgsl"
#include "common/point_light_lookup.wgsl"

fn to_infinity(g: Geometry, s: f32) -> vec3<f32> {
    return transmittance(medium, s) * point_light_g(g.h, g.s_c + s);
}

fn light_factor(ray: ViewRay) -> vec3<f32> {
    return light.radiance.xyz;
}
