// Light-colour texture for coloured shafts: per shadow-map texel, the transmittance of the
// stained glass along the light ray (white where the ray misses the pane).
#include "scene/raycast.wgsl"

struct FullscreenIn {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@fragment
fn light_color_main(in: FullscreenIn) -> @location(0) vec4<f32> {
    let ndc = vec2(in.uv.x * 2.0 - 1.0, 1.0 - in.uv.y * 2.0);
    let ray = light_ray(ndc);
    let far = ray[0] + ray[1] * light.params.y * 4.0;
    return vec4(glass_transmittance(ray[0], far), 1.0);
}
