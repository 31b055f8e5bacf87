// Interpolation along slices of the outdoor inscattering (epipolar_outdoor.ron): every valid
// sample blends the lit fractions its two interpolation sources marched (a ray-marching
// sample keeps its own) and scales the blend by its own ray's coarse unshadowed inscattering
// (outdoor_knots.wgsl): the fraction is smooth along a slice where the sky's inscattering
// curves, so a straight blend of it loses little; alpha 1 marks the sample defined, invalid
// samples get zero. Each takes its own transmittance from the camera to its ray's end (the
// surface, or for the sky the top of the atmosphere or the ground) from the transmittance
// table, which the unwarp filters with the inscattering.
#include "epipolar/common.wgsl"
#include "epipolar/interpolation_sources.wgsl"
#include "epipolar/outdoor_knots.wgsl"

@group(0) @binding(3) var interpolation_source: texture_2d<u32>;
@group(0) @binding(4) var epipolar_z: texture_2d<f32>;
@group(0) @binding(5) var initial_inscatter: texture_2d<f32>;
@group(0) @binding(6) var interpolated_inscatter: texture_storage_2d<rgba16float, write>;
@group(0) @binding(7) var coordinates: texture_2d<f32>;
@group(0) @binding(8) var epipolar_extinction: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(9) var<uniform> atmosphere: Atmosphere;
@group(0) @binding(10) var<uniform> sun: Sun;
@group(0) @binding(11) var transmittance_table: texture_2d<f32>;
@group(0) @binding(12) var linear_clamp: sampler;
@group(0) @binding(13) var multiple_scattering_table: texture_2d<f32>;

@compute @workgroup_size(64, 1)
fn interpolate_outdoor_main(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.x >= epipolar.counts.y || id.y >= epipolar.counts.x {
        return;
    }
    let s = sources(id.xy);
    var inscatter = vec4(0.0);
    var extinction = vec4(0.0);
    if s.valid {
        let a = textureLoad(initial_inscatter, vec2(s.left, id.y), 0).xyz;
        let b = textureLoad(initial_inscatter, vec2(s.right, id.y), 0).xyz;
        let ray = outdoor_ray(textureLoad(coordinates, id.xy, 0).xy,
                              textureLoad(epipolar_z, id.xy, 0).x);
        inscatter = vec4(mix(a, b, s.w) * unshadowed_total(ray, COARSE_STEPS), 1.0);
        extinction = vec4(transmittance_along(ray.eye.h, ray.eye.r, ray.b, ray.end), 1.0);
    }
    textureStore(interpolated_inscatter, id.xy, inscatter);
    textureStore(epipolar_extinction, id.xy, extinction);
}
