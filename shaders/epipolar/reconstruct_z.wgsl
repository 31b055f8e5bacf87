// Camera-space z (positive view depth) from the depth buffer: one thread per pixel. Depth is
// non-linear; z interpolates safely. Depth in [0, 1], 0 at the near plane, 1 at the far.
// With the define OUTDOOR (epipolar_outdoor.ron) a sky pixel (depth 1) takes the view depth
// of the point where its ray leaves the atmosphere or meets the planet's ground, and never
// less than the far plane's, so that it still reads as sky (outdoor_ray.wgsl): near the
// horizon that distance, and the inscattering with it, changes fast from pixel to pixel, and
// refinement and the unwarp's bilateral weights then break there as at a surface's edge.
#include "epipolar/common.wgsl"
#if OUTDOOR
#include "atmosphere/view.wgsl"
#endif

@group(0) @binding(3) var camera_depth: texture_depth_2d;
@group(0) @binding(4) var camera_z: texture_storage_2d<r32float, write>;
#if OUTDOOR
@group(0) @binding(5) var<uniform> atmosphere: Atmosphere;
@group(0) @binding(6) var<uniform> sun: Sun;

fn sky_z(id: vec2<u32>, far: f32) -> f32 {
    let ndc = (vec2<f32>(id) + vec2(0.5)) * camera.screen.zw * vec2(2.0, -2.0) + vec2(-1.0, 1.0);
    let p = camera.inv_view_proj * vec4(ndc, 0.5, 1.0);
    let dir = normalize(p.xyz / p.w - camera.position.xyz);
    let eye = sky_view_eye();
    let span = atmosphere_span(eye.h, eye.r, eye.r * clamp(dot(dir, eye.up), -1.0, 1.0));
    let along = max(dot(dir, camera.forward.xyz), 1.0e-6);
    return max(span.y / atmosphere.origin.w * along, far);
}
#endif

@compute @workgroup_size(8, 8)
fn reconstruct_z_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(camera_z);
    if id.x >= size.x || id.y >= size.y {
        return;
    }
    let d = textureLoad(camera_depth, id.xy, 0);
    let near = camera.clip.x;
    let far = camera.clip.y;
    var z = near * far / (far - d * (far - near));
#if OUTDOOR
    if d >= 1.0 {
        z = sky_z(id.xy, far);
    }
#endif
    textureStore(camera_z, id.xy, vec4(z, 0.0, 0.0, 0.0));
}
