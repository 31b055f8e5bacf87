// Aerial-perspective volume: froxel (i, j, k) of W x H x S holds, for the camera ray
// through screen point ((i + 0.5) / W, (j + 0.5) / H) (through camera.inv_view_proj, as
// common/pixel_ray.wgsl), rgb = the radiance in-scattered between the camera and distance
// D_k = (k + 1) / S * depth along the ray (depth = bitcast<f32>(atmosphere.counts.z) km),
// and a = the mean over rgb of the transmittance over the same distance (Hillaire's grey
// transmittance, for readers that take one factor). The sky pass reads only rgb from here
// and takes the coloured transmittance from the transmittance table at the same distance
// (atmosphere/sky.wgsl), since one grey factor cannot dim blue and red apart. The march
// starts where a camera in space enters the atmosphere and stops at the top (later slices
// repeat the last value); past the ground it goes on at the ground's height, so that a
// froxel beyond it holds an extrapolation that filtering can blend with a neighbour whose
// surface lies farther. Each thread marches its ray once, slice by slice, with
// max(2, ceil(counts.y / S)) equal steps a slice (atmosphere/march.wgsl), each lit or not
// by the planet's shadow at its weighted centre: the steps are short (1 / S of the volume's
// depth or less) and the sunlight fades to nothing at the shadow's edge (its ray grazes the
// ground), so cutting them there, as the sky view's long steps are, would change little.
@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> atmosphere: Atmosphere;
@group(0) @binding(15) var<uniform> sun: Sun;
@group(0) @binding(2) var transmittance_table: texture_2d<f32>;
@group(0) @binding(3) var multiple_scattering_table: texture_2d<f32>;
@group(0) @binding(4) var linear_clamp: sampler;
@group(0) @binding(5) var aerial_perspective_table: texture_storage_3d<rgba16float, write>;

#include "common/scene_types.wgsl"
#include "common/pixel_ray.wgsl"
#include "atmosphere/march.wgsl"
#include "atmosphere/view.wgsl"

@compute @workgroup_size(8, 8, 1)
fn aerial_perspective_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(aerial_perspective_table);
    if id.x >= size.x || id.y >= size.y {
        return;
    }
    // The froxel column's ray: the pixel ray through its centre on a screen of the volume's size.
    let dir = pixel_ray_dir(vec2<f32>(id.xy) + 0.5, vec2<f32>(size.xy));
    let eye = sky_view_eye();
    let mu = clamp(dot(dir, eye.up), -1.0, 1.0);
    let ray = view_ray(eye.h, eye.r, mu, eye.mu_s, dot(dir, sun.direction.xyz));
    var span = atmosphere_span(eye.h, eye.r, ray.b);
    if span.z == 1.0 {
        // Past the ground the march goes on at the ground's height: a look-up that
        // interpolates towards a neighbouring ray meeting the ground sooner than the pixel's
        // surface reads an extrapolation, not the value frozen where that ray met it.
        span.y = line_exit_top(eye.r, ray.b);
    }
    let depth = bitcast<f32>(atmosphere.counts.z);
    let slices = size.z;
    let steps = max(2u, (atmosphere.counts.y + slices - 1u) / slices);
    var acc = inscatter_start();
    var start = 0.0;
    for (var k = 0u; k < slices; k++) {
        let end = depth * f32(k + 1u) / f32(slices);
        // The part of this slice's interval inside the atmosphere.
        let ta = clamp(start, span.x, max(span.y, span.x));
        let tb = clamp(end, span.x, max(span.y, span.x));
        acc = march_equal(acc, ray, ta, tb, steps, true);
        let grey = dot(acc.transmittance, vec3(1.0 / 3.0));
        textureStore(aerial_perspective_table, vec3(id.xy, k), nearest_f16(vec4(acc.radiance, grey)));
        start = end;
    }
}
