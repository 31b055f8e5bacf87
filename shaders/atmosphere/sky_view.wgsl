// Sky-view table: texel (i, j) of W x H holds the radiance L reaching the camera from the
// direction at azimuth phi from the sun and view zenith angle theta: single scattering plus
// scattering * psi_ms, integrated to the top of the atmosphere or to the ground (no light
// reflected by the ground: the scene draws it), atmosphere.counts.y steps of
// atmosphere/common.wgsl's march plan (crowded where the air is densest) over the ray's
// lit pieces, and half as many over the piece in the planet's shadow, each as in
// atmosphere/march.wgsl. Stored encoded: rgb = 256 sqrt(L / E_sun) (per channel, E_sun the
// sun's irradiance), which keeps f16's 11 bits for L / E_sun from 6e-14 to 6e4 (twilight's
// radiance lies orders of magnitude below f16's normal range), a = the single
// scattering's share of L (of its sum over rgb), which the look-up interpolates apart.
// Parameterisation (atmosphere/common.wgsl): phi = pi i / (W - 1) (the sky is symmetric
// about the sun's vertical plane); rows 0 .. H/2 - 1 run from the zenith to the horizon
// with theta = theta_h (1 - a^2), a = 1 - j / (H/2 - 1), rows H/2 .. H - 1 from the horizon
// to the nadir with theta = theta_h + (pi - theta_h) b^2, b = (j - H/2) / (H - H/2 - 1),
// where theta_h is the zenith angle of the ray grazing the ground (cos theta_h = -rho / r);
// the horizon is two texel centres, so filtering never mixes sky and ground. Read with
// atmosphere/sky_lookup.wgsl (texel by texel: the encoding cannot be filtered).
@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> atmosphere: Atmosphere;
@group(0) @binding(15) var<uniform> sun: Sun;
@group(0) @binding(2) var transmittance_table: texture_2d<f32>;
@group(0) @binding(3) var multiple_scattering_table: texture_2d<f32>;
@group(0) @binding(4) var linear_clamp: sampler;
@group(0) @binding(5) var sky_view_table: texture_storage_2d<rgba16float, write>;

#include "common/scene_types.wgsl"
#include "atmosphere/march.wgsl"
#include "atmosphere/view.wgsl"

@compute @workgroup_size(8, 8, 1)
fn sky_view_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(sky_view_table);
    if id.x >= size.x || id.y >= size.y {
        return;
    }
    let eye = sky_view_eye();
    let theta_h = horizon_zenith_angle(eye.h, eye.r);
    let theta = sky_view_row_zenith(id.y, size.y, theta_h);
    let phi = sky_view_column_azimuth(id.x, size.x);
    let mu = cos(theta);
    let sin_s = sqrt(max(1.0 - eye.mu_s * eye.mu_s, 0.0));
    let nu = mu * eye.mu_s + sin(theta) * sin_s * cos(phi);
    let ray = view_ray(eye.h, eye.r, mu, eye.mu_s, nu);
    let span = atmosphere_span(eye.h, eye.r, ray.b);
    var acc = inscatter_start();
    if span.y > span.x {
        acc = march_ray(acc, ray, span.x, span.y, atmosphere.counts.y);
    }
    // 256 sqrt(L / E) spans f16's normal range (6e-5 to 65504) for L / E from 6e-14 to 6e4.
    let per_unit = max(acc.radiance, vec3(0.0)) / max(sun.irradiance.rgb, vec3(1e-30));
    let total = acc.radiance.r + acc.radiance.g + acc.radiance.b;
    let single = acc.single.r + acc.single.g + acc.single.b;
    let share = select(0.0, clamp(single / total, 0.0, 1.0), total > 0.0);
    textureStore(sky_view_table, id.xy, nearest_f16(vec4(256.0 * sqrt(per_unit), share)));
}
