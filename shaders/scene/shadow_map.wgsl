// Shadow map: one light ray per texel (perspective for point and spot lights, orthographic for
// directional), depth of the nearest opaque hit in light clip space, 1 where nothing is hit.
#include "scene/raycast.wgsl"

struct FullscreenIn {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@fragment
fn shadow_map_main(in: FullscreenIn) -> @builtin(frag_depth) f32 {
    let ndc = vec2(in.uv.x * 2.0 - 1.0, 1.0 - in.uv.y * 2.0);
    let ray = light_ray(ndc);
    let hit = cast_scene(ray[0], ray[1], 0.0);
    if hit.t >= NO_HIT {
        return 1.0;
    }
    let clip = light.view_proj * vec4(ray[0] + ray[1] * hit.t, 1.0);
    return clamp(clip.z / clip.w, 0.0, 1.0);
}
