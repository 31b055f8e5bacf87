// Optical-depth table of the outdoor epipolar technique: texel (i, j) of N x N holds the
// density-integrated optical lengths (km) from height h towards the sun to the top of the
// atmosphere: r = Rayleigh's, g = Mie's (multiply by the constituent's ground coefficient
// for its optical depth). Parameterisation with the texel centres at the ends:
// mu_s = -1 + 2 i / (N - 1) across (u), h = (top - ground) j / (N - 1) down (v). Rays that
// meet the ground (mu_s below the horizon at h) hold 1e30 in both, so that any look-up
// interpolating towards them reads a transmittance of 0. The quadrature is the
// transmittance table's (atmosphere/common.wgsl) with 8 segments a leg.
@group(0) @binding(0) var<uniform> atmosphere: Atmosphere;
@group(0) @binding(1) var optical_depth_table: texture_storage_2d<rg32float, write>;

#include "atmosphere/common.wgsl"

// 1e-5 relative at Earth's Mie scale height on the horizon, 1e-8 on the synthetic planet.
const OPTICAL_DEPTH_SEGMENTS: u32 = 8u;

@compute @workgroup_size(8, 8, 1)
fn optical_depth_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(optical_depth_table);
    if id.x >= size.x || id.y >= size.y {
        return;
    }
    let rg = ground_radius();
    let h = (top_radius() - rg) * texel_to_unit(id.y, size.y);
    let r = rg + h;
    let mu_s = -1.0 + 2.0 * texel_to_unit(id.x, size.x);
    let lengths = optical_lengths_to_top(h, r, r * mu_s, OPTICAL_DEPTH_SEGMENTS);
    textureStore(optical_depth_table, id.xy, vec4(lengths.xy, 0.0, 0.0));
}
