// Transmittance table: texel (i, j) of W x H holds rgb = exp(-optical depth) from radius r
// with view zenith cosine mu to the top of the atmosphere, for the rays that do not meet
// the ground (a = 1). Bruneton's parameterisation with the texel centres at the ends:
// x_mu = i / (W - 1), x_r = j / (H - 1); rho = x_r H (rho^2 = r^2 - ground^2,
// H^2 = top^2 - ground^2), d = d_min + x_mu (d_max - d_min) with d_min = top - r and
// d_max = rho + H, the distance to the top, and r mu = (top^2 - r^2 - d^2) / (2 d). So
// column 0 is the vertical rays (mu = 1), the last column the rays grazing the ground and
// row 0 the ground. The optical lengths are Gauss-Legendre quadratures on a substitution
// that crowds the samples where the air is densest (atmosphere/common.wgsl), ozone's tent
// split at its kinks.
@group(0) @binding(0) var<uniform> atmosphere: Atmosphere;
@group(0) @binding(1) var transmittance_table: texture_storage_2d<rgba16float, write>;

#include "atmosphere/common.wgsl"

// 16 segments of 4 points per leg: 1e-7 relative or better on both test planets.
const TRANSMITTANCE_SEGMENTS: u32 = 16u;

@compute @workgroup_size(8, 8, 1)
fn transmittance_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(transmittance_table);
    if id.x >= size.x || id.y >= size.y {
        return;
    }
    let rg = ground_radius();
    let rt = top_radius();
    let big_h = sqrt((rt - rg) * (rt + rg));
    let rho = big_h * texel_to_unit(id.y, size.y);
    let r = sqrt(rho * rho + rg * rg);
    // h from rho^2 = h (h + 2 ground), and top - r from top^2 - r^2 = H^2 - rho^2, without
    // subtracting radii.
    let h = rho * rho / (r + rg);
    let d_min = (big_h - rho) * (big_h + rho) / (rt + r);
    let d_max = rho + big_h;
    let d = d_min + texel_to_unit(id.x, size.x) * (d_max - d_min);
    var b = r;
    if d > 0.0 {
        b = ((big_h - rho) * (big_h + rho) - d * d) / (2.0 * d);
    }
    let lengths = optical_lengths(h, r, b, d, TRANSMITTANCE_SEGMENTS);
    textureStore(transmittance_table, id.xy, nearest_f16(vec4(exp(-extinction_of(lengths)), 1.0)));
}
