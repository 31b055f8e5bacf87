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

fn unshadowed(ray: ViewRay) -> vec3<f32> {
    var lit = vec2(0.0, ray.length);
    if light.kind.x == LIGHT_SPOT {
        lit = cone_interval(ray);
    }
    if lit.y <= lit.x {
        return vec3(0.0);
    }
    if light.position.w == 0.0 {
        // Constant phase angle, no falloff: E P_sigma(cos) (T(a) - T(b)) / beta.
        let phase = p_sigma(medium, dot(ray.dir, -light.direction.xyz));
        return light.radiance.xyz * phase * attenuated_length(medium.extinction.xyz, lit.x, lit.y);
    }
    return light_factor(ray) * (to_infinity(ray, lit.x) - to_infinity(ray, lit.y));
}

// Ratio clamp: f16 storage of the marched value and the cone's two clippings (UV circle,
// quadric) may put a lit ratio slightly above 1.
const MAX_LIT_RATIO: f32 = 1.00390625;

// The shadowed fraction 1 - marched / unshadowed per channel (f16 holds it to 2^-11 of itself,
// where the ratio near 1 would lose 2^-11 absolute); w = 1 where the ray sees any unshadowed
// light (the fraction is defined), 0 where it sees none.
fn shadowed_fraction(marched: vec3<f32>, ray: ViewRay) -> vec4<f32> {
    let u = unshadowed(ray);
    let defined = u > vec3(0.0);
    let ratio = clamp(marched / max(u, vec3(1.0e-30)), vec3(0.0), vec3(MAX_LIT_RATIO));
    return vec4(select(vec3(0.0), vec3(1.0) - ratio, defined), select(0.0, 1.0, any(defined)));
}
