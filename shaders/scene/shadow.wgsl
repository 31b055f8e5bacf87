// Light visibility of a world point: 2x2 PCF in the shadow map (hardware comparison with
// bilinear weights), the spot cone, and "outside the frustum is lit" for point lights.
#include "scene/bindings.wgsl"

@group(0) @binding(5) var shadow_map: texture_depth_2d;
@group(0) @binding(6) var shadow_compare: sampler_comparison;

// Shadow-map UV (top-left origin), depth, and w = 1 when in front of the light, of a point's
// light clip coordinates.
fn shadow_coords(clip: vec4<f32>) -> vec4<f32> {
    if clip.w <= 0.0 {
        return vec4(0.0, 0.0, 0.0, 0.0);
    }
    let ndc = clip.xyz / clip.w;
    return vec4(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5, ndc.z, 1.0);
}

// 1 inside the spot cone (every point for other lights).
fn in_cone(p: vec3<f32>) -> f32 {
    if light.kind.x != LIGHT_SPOT {
        return 1.0;
    }
    let to_p = normalize(p - light.position.xyz);
    return select(0.0, 1.0, dot(to_p, light.direction.xyz) >= light.direction.w);
}

// PCF visibility at shadow coordinates `s` (from shadow_coords) with a depth bias.
fn pcf(s: vec4<f32>, bias: f32) -> f32 {
    let outside = s.w == 0.0 || any(s.xy < vec2(0.0)) || any(s.xy > vec2(1.0)) || s.z > 1.0;
    if outside {
        // Beyond the shadow frustum (or box) point lights and the sun light everything, as
        // they light the medium there; a spot light has no light outside its cone anyway.
        return select(1.0, 0.0, light.kind.x == LIGHT_SPOT);
    }
    return textureSampleCompareLevel(shadow_map, shadow_compare, s.xy, s.z - bias);
}

// World size of one shadow-map texel at a point of light clip coordinates `clip`: a
// perspective light's clip w is the point's depth in the light's view.
fn shadow_texel_size(clip: vec4<f32>) -> f32 {
    let texel = 2.0 * light.frustum.x / light.radiance.w;
    if light.kind.x == LIGHT_DIRECTIONAL {
        return texel;
    }
    return max(clip.w, 1e-4) * texel;
}

// Visibility of a surface point with normal n: offset along the normal by 1.5 texels so a
// surface does not shadow itself, then PCF and the cone. The light's matrix is read once for
// both points (the offset is linear in clip space): a fragment stage reads uniform blocks
// bound as storage lane by lane on lavapipe.
fn surface_visibility(p: vec3<f32>, n: vec3<f32>) -> f32 {
    let view_proj = light.view_proj;
    let clip = view_proj * vec4(p, 1.0);
    let offset = view_proj * vec4(n * (1.5 * shadow_texel_size(clip)), 0.0);
    return pcf(shadow_coords(clip + offset), 0.0) * in_cone(p);
}
