// Directional light: exp(-beta s), scaled once per pixel by E P_sigma(cos) / beta_ext.
#include "brute_force.wgsl"

fn to_infinity(g: Geometry, s: f32) -> vec3<f32> {
    return transmittance(medium, s);
}

fn light_factor(ray: ViewRay) -> vec3<f32> {
    let cos_theta = dot(ray.dir, -light.direction.xyz);
    return light.radiance.xyz * p_sigma(medium, cos_theta) / max(medium.extinction.xyz, vec3(1e-20));
}
