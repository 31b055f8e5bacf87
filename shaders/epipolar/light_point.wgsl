// Point and spot light pieces of the march core: the semi-analytic integral to infinity from
// the table (common/point_light_lookup.wgsl): G(h, a) with h = light-to-ray distance and
// a = signed coordinate from the light's projection onto the ray.
#include "common/point_light_lookup.wgsl"

fn to_infinity(ray: ViewRay, s: f32) -> vec3<f32> {
    let to_light = light.position.xyz - ray.origin;
    let t_light = dot(to_light, ray.dir);
    let h = length(to_light - ray.dir * t_light);
    return transmittance(medium, s) * point_light_g(h, s - t_light);
}

fn light_factor(ray: ViewRay) -> vec3<f32> {
    return light.radiance.xyz;
}
