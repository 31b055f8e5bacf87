// Reading the transmittance table (atmosphere/transmittance.wgsl writes it): the
// transmittance to the top of the atmosphere by (r, mu) in Bruneton's parameterisation, to
// the sun, and between two points of a ray as a quotient of two look-ups. The including
// shader declares `atmosphere`, `transmittance_table: texture_2d<f32>` and
// `linear_clamp: sampler`.
#include "atmosphere/common.wgsl"

// Transmittance from (h, r, b = r mu) to the top, for a ray that does not meet the ground.
fn transmittance_to_top(h_in: f32, r_in: f32, b_in: f32) -> vec3<f32> {
    var h = h_in;
    var r = r_in;
    var b = b_in;
    // The table covers the atmosphere's shell; a point outside it is moved onto its faces.
    if h_in < 0.0 || r_in > top_radius() {
        r = clamp(r_in, ground_radius(), top_radius());
        h = r - ground_radius();
        b = r * clamp(b_in / max(r_in, 1e-30), -1.0, 1.0);
    }
    let unit = transmittance_unit(h, r, b);
    let size = textureDimensions(transmittance_table);
    let uv = vec2(unit_to_texture(unit.x, size.x), unit_to_texture(unit.y, size.y));
    return textureSampleLevel(transmittance_table, linear_clamp, uv, 0.0).rgb;
}

// Transmittance of sunlight reaching height h (radius r) with the sun at zenith cosine mu_s:
// 0 where the planet stands in front of the sun (its ray towards the sun meets the ground).
// Where the sun is below the local horizon that ray dips to a lowest point (radius r_p,
// r_p^2 - ground^2 = rho^2 - (r mu_s)^2) before it rises to the top, and its transmittance
// can lie far below f16's normal range (6e-5), where the table's texels keep few digits and
// their interpolation fails; it is formed instead from larger values: the chord through the
// lowest point transmits T(r_p, horizontal)^2, and the part of it behind r, which rises to
// the top from (r, -mu_s), is divided out. Above the horizon the first look-up is of the
// ray itself and the second repeats it: one path, not a branch, whose both sides a CPU
// rasteriser would run (llvmpipe masks lanes rather than skipping code).
fn transmittance_to_sun(h: f32, r: f32, mu_s: f32) -> vec3<f32> {
    let b = r * mu_s;
    let below = b < 0.0;
    let rg = ground_radius();
    let q = max(rho_squared(max(h, 0.0)) - b * b, 0.0);
    let rp = sqrt(rg * rg + q);
    let first = transmittance_to_top(select(h, q / (rp + rg), below), select(r, rp, below),
                                     select(b, 0.0, below));
    let second = transmittance_to_top(h, r, abs(b));
    let t = select(first, min(first * first / max(second, vec3(1e-30)), vec3(1.0)), below);
    return select(t, vec3(0.0), meets_ground(h, b));
}

// Transmittance between the origin (h, r, b = r mu) of a ray inside the atmosphere and its
// point at distance d (not beyond the ground): T(origin) / T(point) along the ray for an
// ascending ray, T(point) / T(origin) along the reversed ray for a descending one, so that
// both quotients are of rays that rise to the top without meeting the ground.
fn transmittance_along(h: f32, r: f32, b: f32, d: f32) -> vec3<f32> {
    if d <= 0.0 {
        return vec3(1.0);
    }
    let hd = max(height_along(h, r, b, d), 0.0);
    let rd = ground_radius() + hd;
    // r_d mu_d = r mu + d.
    let bd = b + d;
    var t: vec3<f32>;
    if b < 0.0 {
        t = transmittance_to_top(hd, rd, -bd) / max(transmittance_to_top(h, r, -b), vec3(1e-30));
    } else {
        t = transmittance_to_top(h, r, b) / max(transmittance_to_top(hd, rd, bd), vec3(1e-30));
    }
    return min(t, vec3(1.0));
}
