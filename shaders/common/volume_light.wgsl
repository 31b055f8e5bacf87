// Light scattered towards the camera per unit length at one point of the medium, for the
// methods that sample the medium at points (froxel grid, per-pixel march); docs/methods.md.
// The including shader declares `camera`, `light`, `medium`, `fn shaft_color(uv: vec2<f32>)
// -> vec3<f32>` (stained glass, or 1 without) and, with SHADOWED, `shadow_map` and
// `shadow_compare`; without SHADOWED (a scene with nothing to shadow the light) every point in
// the light's frustum is lit.
#include "common/medium.wgsl"

// Shadow-map UV (top-left origin), depth, and w = 1 when in front of the light.
fn volume_shadow_coords(p: vec3<f32>) -> vec4<f32> {
    let clip = light.view_proj * vec4(p, 1.0);
    if clip.w <= 0.0 {
        return vec4(0.0);
    }
    let ndc = clip.xyz / clip.w;
    return vec4(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5, ndc.z, 1.0);
}

// Light reaching p through the shadow map (2x2 PCF), the spot cone and the glass, as the
// brute force sees it: beyond the shadow frustum a point light or the sun lights the medium,
// a spot light does not.
fn volume_visibility(p: vec3<f32>) -> vec3<f32> {
    let spot = light.kind.x == LIGHT_SPOT;
    if spot {
        let to_p = normalize(p - light.position.xyz);
        if dot(to_p, light.direction.xyz) < light.direction.w {
            return vec3(0.0);
        }
    }
    let s = volume_shadow_coords(p);
    let outside = s.w == 0.0 || any(s.xy < vec2(0.0)) || any(s.xy > vec2(1.0)) || s.z > 1.0
        || s.z < 0.0;
    if outside {
        return vec3(select(1.0, 0.0, spot));
    }
#if SHADOWED
    let lit = textureSampleCompareLevel(shadow_map, shadow_compare, s.xy, s.z);
    return lit * shaft_color(s.xy);
#else
    return shaft_color(s.xy);
#endif
}

// Unshadowed inscattering density at p seen along unit view direction v: E P_sigma(cos) for
// the sun, I exp(-beta r) P_sigma(cos) / r^2 for point and spot lights (section 1).
fn volume_density(p: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    if light.kind.x == LIGHT_DIRECTIONAL {
        return light.radiance.xyz * p_sigma(medium, dot(v, -light.direction.xyz));
    }
    let to_light = light.position.xyz - p;
    let r2 = max(dot(to_light, to_light), 1e-12);
    let r = sqrt(r2);
    let falloff = exp(-medium.extinction.xyz * r) / r2;
    return light.radiance.xyz * falloff * p_sigma(medium, dot(v, to_light / r));
}

// Density times visibility: what a sample of the medium adds per unit length.
fn volume_inscatter(p: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    return volume_density(p, v) * volume_visibility(p);
}

// (1 - exp(-beta len)) / beta per channel: a constant density integrated over one step of
// length len, dimmed over the step itself; tends to len as beta -> 0.
fn step_weight(len: f32) -> vec3<f32> {
    return attenuated_length(medium.extinction.xyz, 0.0, len);
}
