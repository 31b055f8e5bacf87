// Reading the multiple-scattering table (atmosphere/multiple_scattering.wgsl writes it):
// psi_ms, the orders past the first per unit scattering, by height and sun zenith cosine.
// The including shader declares `multiple_scattering_table: texture_2d<f32>` and
// `linear_clamp`.
#include "atmosphere/common.wgsl"

fn multiple_scattering(h: f32, mu_s: f32) -> vec3<f32> {
    let unit = multiple_scattering_unit(h, mu_s);
    let size = textureDimensions(multiple_scattering_table);
    let uv = vec2(unit_to_texture(unit.x, size.x), unit_to_texture(unit.y, size.y));
    return textureSampleLevel(multiple_scattering_table, linear_clamp, uv, 0.0).rgb;
}
