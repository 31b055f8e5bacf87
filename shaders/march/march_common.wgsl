// Fixed-step ray march (docs/methods.md): STEPS equal steps from the camera to the pixel's
// surface (or the far plane); each step adds the scattering density at one point of it,
// times the light's visibility there, integrated analytically over the step and dimmed by
// the medium in front of it. Without jitter the point is the step's middle; with JITTER = 1
// it moves within the step by a per-pixel noise, trading banding for noise.
// march.wgsl includes it with or without the stained glass (its COLORED define) and the
// shadow map (SHADOWED).
@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> light: Light;
@group(0) @binding(2) var<uniform> medium: Medium;
@group(0) @binding(3) var camera_depth: texture_depth_2d;
#if SHADOWED
@group(0) @binding(4) var shadow_map: texture_depth_2d;
@group(0) @binding(5) var shadow_compare: sampler_comparison;
#endif
@group(0) @binding(6) var scene_radiance: texture_2d<f32>;
// Full resolution: the radiance with inscattering added.
@group(0) @binding(7) var scattered: texture_storage_2d<rgba16float, write>;
// Half resolution: inscattering (rgb) and the traced length (a) of every other pixel.
@group(0) @binding(8) var march_half: texture_storage_2d<rgba32float, write>;

#include "common/volume_light.wgsl"
#include "common/pixel_ray.wgsl"

// Steps per ray (the graph's `march.steps`).
override STEPS: u32 = 64u;
// 1 moves each step's sample by a per-pixel noise (the graph's `march.jitter`).
override JITTER: f32 = 0.0;

// Interleaved gradient noise in [0, 1): one value per pixel, decorrelated between neighbours.
fn pixel_noise(pixel: vec2<f32>) -> f32 {
    return fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
}

// Inscattering along the view ray of full-resolution pixel `pixel` (integer coordinates),
// and the ray's traced length.
fn march_pixel(pixel: vec2<u32>) -> vec4<f32> {
    let screen = vec2<f32>(textureDimensions(camera_depth));
    let centre = vec2<f32>(pixel) + 0.5;
    let dir = pixel_ray_dir(centre, screen);
    let ray_length = pixel_ray_length(centre, screen, textureLoad(camera_depth, pixel, 0));
    let step = ray_length / f32(STEPS);
    let offset = mix(0.5, pixel_noise(vec2<f32>(pixel)), JITTER);
    let weight = step_weight(step);
    let dim = transmittance(medium, step);
    var trans = vec3(1.0);
    var sum = vec3(0.0);
    for (var i = 0u; i < STEPS; i++) {
        let p = camera.position.xyz + dir * ((f32(i) + offset) * step);
        sum += trans * volume_inscatter(p, dir) * weight;
        trans *= dim;
    }
    return vec4(sum, ray_length);
}

// Full resolution: one ray per pixel, composited over the attenuated scene radiance.
fn march_full(pixel: vec2<u32>) {
    if any(pixel >= textureDimensions(scattered)) {
        return;
    }
    let m = march_pixel(pixel);
    var radiance = vec3(0.0);
    if textureLoad(camera_depth, pixel, 0) < 1.0 {
        radiance = textureLoad(scene_radiance, pixel, 0).xyz;
    }
    let color = radiance * transmittance(medium, m.w) + m.xyz;
    textureStore(scattered, pixel, vec4(color, 1.0));
}

// Half resolution: texel `texel` marches the ray of full-resolution pixel 2 texel (the top
// left of its 2 x 2 block, so its depth is a real surface's, never an average).
fn march_half_res(texel: vec2<u32>) {
    let full = textureDimensions(camera_depth);
    if any(texel >= textureDimensions(march_half)) {
        return;
    }
    let pixel = min(texel * 2u, full - 1u);
    textureStore(march_half, texel, march_pixel(pixel));
}
