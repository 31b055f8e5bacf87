// The unshadowed inscattering of a view ray: its lit interval (all of it, or the part inside a
// spot light's cone) integrated in closed form, with the point-light table for point and spot
// lights. Interpolation and unwarp carry the ratio of marched to unshadowed inscattering,
// which varies far more slowly than the inscattering itself near a light and is zero outside
// a cone, and multiply it back by this at the pixel. The includer binds `medium`,
// `point_light_table` and `linear_clamp`. Rule of the ratios: interpolate.rs.
#include "epipolar/common.wgsl"
#include "common/medium.wgsl"
#include "epipolar/cone_interval.wgsl"
#include "epipolar/light_point.wgsl"

// The ray's lit interval: all of it, or a spot light's cone (x >= y when empty).
fn lit_interval(ray: ViewRay) -> vec2<f32> {
    if light.kind.x == LIGHT_SPOT {
        return cone_interval(ray);
    }
    return vec2(0.0, ray.length);
}

// Point and spot lights: the table's integral to infinity at both ends of the lit interval.
fn unshadowed_positional(ray: ViewRay) -> vec3<f32> {
    let lit = lit_interval(ray);
    if lit.y <= lit.x {
        return vec3(0.0);
    }
    return light_factor(ray) * (to_infinity(ray, lit.x) - to_infinity(ray, lit.y));
}

// Directional light: constant phase angle, no falloff, E P_sigma(cos) (T(0) - T(L)) / beta.
// Binds no table, so that a directional frame needs none.
fn unshadowed_directional(ray: ViewRay) -> vec3<f32> {
    let phase = p_sigma(medium, dot(ray.dir, -light.direction.xyz));
    return light.radiance.xyz * phase * attenuated_length(medium.extinction.xyz, 0.0, max(ray.length, 0.0));
}

// Ratio clamp: f16 storage of the marched value and the cone's two clippings (UV circle,
// quadric) may put a lit ratio slightly above 1.
const MAX_LIT_RATIO: f32 = 1.00390625;

// The shadowed fraction 1 - marched / unshadowed per channel (f16 holds it to 2^-11 of itself,
// where the ratio near 1 would lose 2^-11 absolute); w = 1 where the ray sees any unshadowed
// light (the fraction is defined), 0 where it sees none.
fn shadowed_fraction(marched: vec3<f32>, u: vec3<f32>) -> vec4<f32> {
    let defined = u > vec3(0.0);
    let ratio = clamp(marched / max(u, vec3(1.0e-30)), vec3(0.0), vec3(MAX_LIT_RATIO));
    return vec4(select(vec3(0.0), vec3(1.0) - ratio, defined), select(0.0, 1.0, any(defined)));
}
