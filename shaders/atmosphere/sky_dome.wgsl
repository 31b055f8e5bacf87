// The dome from the tables: a lat-long image of the sky seen from the camera's position,
// texel (i, j) of w x h looking in atmosphere/view.wgsl's dome_direction (azimuth
// 2 pi (i + 0.5) / w from the sun's, elevation (pi / 2)(1 - (j + 0.5) / h)). rgb = the
// sky-view table's radiance with the same look-up as the sky pass (no sun disc), a = the
// mean over rgb of the view ray's transmittance to the top from the transmittance table
// (0 where the ray meets the ground): atmosphere/sky_brute_force.wgsl's dome without tables
// is the reference.
@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> atmosphere: Atmosphere;
@group(0) @binding(15) var<uniform> sun: Sun;
@group(0) @binding(2) var transmittance_table: texture_2d<f32>;
@group(0) @binding(3) var sky_view_table: texture_2d<f32>;
@group(0) @binding(4) var linear_clamp: sampler;

#include "common/scene_types.wgsl"
#include "atmosphere/sky_lookup.wgsl"

struct FullscreenIn {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@fragment
fn sky_dome_main(in: FullscreenIn) -> @location(0) vec4<f32> {
    let eye = sky_view_eye();
    let dir = dome_direction(eye, in.uv);
    var grey = 0.0;
    if !meets_ground(eye.h, eye.r * dot(dir, eye.up)) {
        grey = dot(view_transmittance_table(eye, dir, 1e30), vec3(1.0 / 3.0));
    }
    return vec4(sky_view_radiance(eye, dir), grey);
}
