// Apply (docs/methods.md): each pixel reads the integrated volume with one trilinear lookup at
// its own depth and adds it to the scene radiance, dimmed by the transmittance over the
// pixel's exact distance (closed form in a homogeneous medium).
#include "common/scene_types.wgsl"

@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> medium: Medium;
@group(0) @binding(2) var camera_depth: texture_depth_2d;
@group(0) @binding(3) var scene_radiance: texture_2d<f32>;
@group(0) @binding(4) var froxel_integrated: texture_3d<f32>;
@group(0) @binding(5) var linear_clamp: sampler;
@group(0) @binding(6) var scattered: texture_storage_2d<rgba16float, write>;

#include "common/medium.wgsl"
#include "froxel/grid.wgsl"

// Inscattering from the camera to view depth z at screen position `pixel`: texel k holds
// slice boundary k + 1, so boundary t sits at texel coordinate t - 1; before boundary 1 the
// value falls linearly to 0 at the camera.
fn integrated_at(pixel: vec2<f32>, z: f32) -> vec3<f32> {
    let dims = vec3<f32>(textureDimensions(froxel_integrated));
    let t = depth_slice(z, dims.z);
    let uv = pixel / (TILE * dims.xy);
    let w = (max(t, 1.0) - 0.5) / dims.z;
    let value = textureSampleLevel(froxel_integrated, linear_clamp, vec3(uv, w), 0.0).xyz;
    return value * min(t, 1.0);
}

@compute @workgroup_size(8, 8, 1)
fn froxel_apply_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(scattered);
    if any(id.xy >= size) {
        return;
    }
    let screen = vec2<f32>(size);
    let pixel = vec2<f32>(id.xy) + 0.5;
    let depth = textureLoad(camera_depth, id.xy, 0);
    let dir = pixel_ray_dir(pixel, screen);
    let ray_length = pixel_ray_length(pixel, screen, depth);
    var radiance = vec3(0.0);
    if depth < 1.0 {
        radiance = textureLoad(scene_radiance, id.xy, 0).xyz;
    }
    let z = ray_length * dot(dir, camera.forward.xyz);
    let inscattered = integrated_at(pixel, z);
    let color = radiance * transmittance(medium, ray_length) + inscattered;
    textureStore(scattered, id.xy, vec4(color, 1.0));
}
