// Point and spot lights: G(h, a) from the point-light table, scaled by the intensity.
#include "brute_force.wgsl"

fn to_infinity(g: Geometry, s: f32) -> vec3<f32> {
    let range = light.params.w;
    let uv = vec2((g.s_c + s + range) / (2.0 * range), g.h / range);
    return transmittance(medium, s) * textureSampleLevel(point_light_table, linear_clamp, uv, 0.0).xyz;
}

fn light_factor(ray: ViewRay) -> vec3<f32> {
    return light.radiance.xyz;
}
