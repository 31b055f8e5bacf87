// Scene passes for a light nothing shadows (`shadow_casters` 0): the camera pass without the
// shadow map, its surfaces lit wherever the light reaches (the spot cone alone limits it), and
// for the brute-force reference, which still marches, a shadow map with nothing in it.
#include "scene/camera.wgsl"

// A surface lit wherever the light reaches; the sky is black.
fn shade_unshadowed(s: Surface) -> Shaded {
    if !s.hit {
        return Shaded(vec4(0.0, 0.0, 0.0, 1.0), 1.0);
    }
    return Shaded(vec4(direct_unshadowed(s) + s.albedo * surfaces.ambient.x, 1.0), s.depth);
}

// What the light alone reflects where nothing shadows it (no ambient).
fn direct_unshadowed(s: Surface) -> vec3<f32> {
    let e = irradiance_at(s.p);
    let cos_n = max(dot(s.n, e[1]), 0.0);
    return s.albedo / PI * e[0] * (cos_n * in_cone(s.p));
}

@fragment
fn camera_unshadowed_main(in: FullscreenIn) -> Shaded {
    return shade_unshadowed(camera_surface(in.uv));
}

// Depth 1 everywhere: what the shadow map holds where no primitive is hit.
@fragment
fn shadow_map_cleared_main() -> @builtin(frag_depth) f32 {
    return 1.0;
}
