// The brute force for every light and glass permutation: the pass's defines POINT_LIGHT
// (point and spot lights, G(h, a) from the point-light table; otherwise the sun, exp(-beta s)
// scaled once per pixel by E P_sigma(cos) / beta_ext) and COLORED (stained glass, through the
// light-colour texture) pick the pieces brute_force.wgsl leaves to its includer.
#include "brute_force.wgsl"
#if POINT_LIGHT
#include "common/point_light_lookup.wgsl"

fn to_infinity(g: Geometry, s: f32) -> vec3<f32> {
    return transmittance(medium, s) * point_light_g(g.h, g.s_c + s);
}

fn light_factor(ray: ViewRay) -> vec3<f32> {
    return light.radiance.xyz;
}
#else
fn to_infinity(g: Geometry, s: f32) -> vec3<f32> {
    return transmittance(medium, s);
}

fn light_factor(ray: ViewRay) -> vec3<f32> {
    let cos_theta = dot(ray.dir, -light.direction.xyz);
    return light.radiance.xyz * p_sigma(medium, cos_theta) / max(medium.extinction.xyz, vec3(1e-20));
}
#endif

#include "common/shaft_color.wgsl"

@compute @workgroup_size(8, 8, 1)
fn brute_force_main(@builtin(global_invocation_id) id: vec3<u32>) {
    run(id.xy);
}
