// Point and spot light pieces of the march core: the semi-analytic integral to infinity from
// the table (common/point_light_lookup.wgsl): G(h, a) with h = light-to-ray distance and
// a = signed coordinate from the light's projection onto the ray.
#include "common/point_light_lookup.wgsl"

// Fractions of the pixel footprint at the light below which h is floored: a point light's
// own pixel (and those round it) stays within 0.58 .. 1.31 of exact at 0.4; a spot light's
// apex, whose lit stretch is shorter than a pixel, flickers between frames below about 2.
const EPIPOLE_FOOTPRINT_POINT: f32 = 0.4;
const EPIPOLE_FOOTPRINT_SPOT: f32 = 2.0;

// False while the fix-up marches a pixel's own ray: that value is the pixel's alone, not
// spread to its neighbours, so it takes the ray's own h as the brute force does.
var<private> floor_at_epipole: bool = true;

fn use_own_ray() {
    floor_at_epipole = false;
}

fn to_infinity(ray: ViewRay, s: f32) -> vec3<f32> {
    let to_light = light.position.xyz - ray.origin;
    let t_light = dot(to_light, ray.dir);
    // A sample stands for its pixel: closer to the light than a fraction of the pixel's
    // footprint there, the 1/h peak of the one ray would spread through the interpolation.
    let fraction = select(EPIPOLE_FOOTPRINT_POINT, EPIPOLE_FOOTPRINT_SPOT, light.kind.x == LIGHT_SPOT)
        * select(0.0, 1.0, floor_at_epipole);
    let footprint = abs(t_light) * 2.0 * camera.clip.z * camera.screen.w;
    let h = max(length(to_light - ray.dir * t_light), fraction * footprint);
    return transmittance(medium, s) * point_light_g(h, s - t_light);
}

fn light_factor(ray: ViewRay) -> vec3<f32> {
    return light.radiance.xyz;
}
