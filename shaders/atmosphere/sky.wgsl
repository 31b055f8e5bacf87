// The sky pass: the scene's surfaces seen through the atmosphere, and the sky and the sun's
// disc where no surface is, from the tables. A surface pixel (camera_depth < 1) gives
//   scene_radiance * T_sun(surface) * T_view + inscatter,
// T_sun from the transmittance table at the surface's height and sun zenith (the scene was
// lit by the unattenuated sun; 0 where the planet hides the sun), T_view the coloured
// transmittance from the camera to the surface as a quotient of two transmittance-table
// look-ups (atmosphere/sky_lookup.wgsl), and the inscatter from the aerial-
// perspective volume at the surface's distance (its rgb; linear from 0 at the camera to the
// first slice; beyond the volume's depth its last slice, and T_view is then taken at that
// depth too, so that the two stay the same stretch of air). A sky pixel reads the sky-view
// table in its direction and adds the sun's disc, irradiance / (pi alpha^2) times the
// transmittance along the view ray where the angle to the sun is under its angular radius
// alpha and the ray does not meet the ground.
@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> atmosphere: Atmosphere;
@group(0) @binding(15) var<uniform> sun: Sun;
@group(0) @binding(2) var camera_depth: texture_depth_2d;
@group(0) @binding(3) var scene_radiance: texture_2d<f32>;
@group(0) @binding(4) var transmittance_table: texture_2d<f32>;
@group(0) @binding(5) var sky_view_table: texture_2d<f32>;
@group(0) @binding(6) var aerial_perspective_table: texture_3d<f32>;
@group(0) @binding(7) var linear_clamp: sampler;

#include "common/scene_types.wgsl"
#include "common/pixel_ray.wgsl"
#include "atmosphere/sky_lookup.wgsl"

struct FullscreenIn {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

// In-scattered radiance from the camera to `distance` (km) along the ray through screen
// point `uv`, from the aerial-perspective volume.
fn aerial_inscatter(uv: vec2<f32>, distance: f32) -> vec3<f32> {
    let slices = f32(textureDimensions(aerial_perspective_table).z);
    let depth = bitcast<f32>(atmosphere.counts.z);
    // Slice k holds distance (k + 1) / slices * depth.
    let s = distance / depth * slices - 1.0;
    let w = (clamp(s, 0.0, slices - 1.0) + 0.5) / slices;
    let value = textureSampleLevel(aerial_perspective_table, linear_clamp, vec3(uv, w), 0.0);
    return value.rgb * clamp(s + 1.0, 0.0, 1.0);
}

@fragment
fn sky_main(in: FullscreenIn) -> @location(0) vec4<f32> {
    let pixel = in.position.xy;
    let size = vec2<f32>(textureDimensions(camera_depth));
    let dir = pixel_ray_dir(pixel, size);
    let eye = sky_view_eye();
    let depth = textureLoad(camera_depth, vec2<i32>(pixel), 0);
    if depth < 1.0 {
        let surface = surface_point(pixel, size, depth);
        let radiance = textureLoad(scene_radiance, vec2<i32>(pixel), 0).rgb;
        let reach = min(surface.distance, bitcast<f32>(atmosphere.counts.z));
        let t_view = view_transmittance_table(eye, dir, reach);
        let t_sun = transmittance_to_sun(surface.h, surface.r, surface.mu_s);
        let inscatter = aerial_inscatter(pixel / size, surface.distance);
        return vec4(radiance * t_sun * t_view + inscatter, 1.0);
    }
    let sky = sky_view_radiance(eye, dir);
    var sun = vec3(0.0);
    if in_sun_disc(eye, dir) {
        sun = sun_disc_radiance() * view_transmittance_table(eye, dir, 1e30);
    }
    return vec4(sky + sun, 1.0);
}
