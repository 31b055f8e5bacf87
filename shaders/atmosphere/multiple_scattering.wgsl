// Multiple-scattering table (Hillaire 2020, section 5.5): texel (i, j) of N x N holds
// psi_ms, the radiance per unit sun irradiance that every order of scattering past the
// first sends into a point, already averaged over directions (an isotropic phase), so that
// the sky passes add scattering(x) * psi_ms * E_sun. Parameterisation with the texel
// centres at the ends: mu_s = -1 + 2 i / (N - 1) (the sun's zenith cosine) across,
// h = (top - ground) j / (N - 1) down. For each texel, 64 directions of a spherical
// Fibonacci set (equal weights) are marched to the top or the ground:
//   L2 = mean over directions of the single scattering with isotropic phase, plus the lit
//        Lambertian ground (albedo / pi) where the ray ends on it;
//   f  = mean over directions of the scattering integrated against the view ray's
//        transmittance (the share of isotropic light scattered once more);
// psi_ms = L2 (1 + f + ... + f^(k-1)) with k = atmosphere.counts.x: 0 writes 0, 1 the
// second order alone, 255 the whole series L2 / (1 - f). rgb = psi_ms, a = 1.
@group(0) @binding(0) var<uniform> atmosphere: Atmosphere;
@group(0) @binding(1) var transmittance_table: texture_2d<f32>;
@group(0) @binding(2) var linear_clamp: sampler;
@group(0) @binding(3) var multiple_scattering_table: texture_storage_2d<rgba16float, write>;

#include "atmosphere/transmittance_lookup.wgsl"

const MS_DIRECTIONS: u32 = 64u;
const MS_STEPS: u32 = 32u;
// pi (3 - sqrt(5)): successive Fibonacci directions turn by it about the axis.
const GOLDEN_ANGLE: f32 = 2.39996322972865;

@compute @workgroup_size(8, 8, 1)
fn multiple_scattering_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(multiple_scattering_table);
    if id.x >= size.x || id.y >= size.y {
        return;
    }
    let orders = atmosphere.counts.x;
    if orders == 0u {
        textureStore(multiple_scattering_table, id.xy, vec4(0.0, 0.0, 0.0, 1.0));
        return;
    }
    let rg = ground_radius();
    let mu_s = -1.0 + 2.0 * texel_to_unit(id.x, size.x);
    let sin_s = sqrt(max(1.0 - mu_s * mu_s, 0.0));
    let h = (top_radius() - rg) * texel_to_unit(id.y, size.y);
    let r = rg + h;
    let isotropic = 1.0 / (4.0 * ATMOSPHERE_PI);
    var l2 = vec3(0.0);
    var f = vec3(0.0);
    for (var k = 0u; k < MS_DIRECTIONS; k++) {
        // Direction (sin cos phi, mu, sin sin phi) with y up; the sun is (sin_s, mu_s, 0).
        let mu = 1.0 - (2.0 * f32(k) + 1.0) / f32(MS_DIRECTIONS);
        let sin_v = sqrt(max(1.0 - mu * mu, 0.0));
        let nu = sin_v * cos(GOLDEN_ANGLE * f32(k)) * sin_s + mu * mu_s;
        let b = r * mu;
        let span = atmosphere_span(h, r, b);
        let plan = march_plan(MS_STEPS, span.x, span.y, lowest_point(span, b), h, r, b);
        var transmittance = vec3(1.0);
        var single = vec3(0.0);
        var once_more = vec3(0.0);
        for (var i = 0u; i < plan.n; i++) {
            let seg = plan_segment(plan, i);
            let dt = seg.y - seg.x;
            let t = 0.5 * (seg.x + seg.y);
            let ht = max(height_along(h, r, b, t), 0.0);
            let rt = rg + ht;
            let d = densities(ht);
            let scattering = rayleigh_scattering_of(d) + mie_scattering_of(d);
            let sigma = extinction_of(d);
            // Integral of the transmittance over the step, from its start.
            let weight = transmittance * dt * one_minus_exp_over(sigma * dt);
            let sun = transmittance_to_sun(ht, rt, (r * mu_s + t * nu) / rt);
            single += weight * scattering * sun * isotropic;
            once_more += weight * scattering;
            transmittance *= exp(-sigma * dt);
        }
        if span.z == 1.0 {
            // The ground at the ray's end, lit by the sun at its own zenith cosine.
            let mu_g = clamp((r * mu_s + span.y * nu) / rg, -1.0, 1.0);
            let sun = transmittance_to_sun(0.0, rg, mu_g);
            single += transmittance * sun * max(mu_g, 0.0) * atmosphere.ground_albedo.rgb
                / ATMOSPHERE_PI;
        }
        l2 += single;
        f += once_more;
    }
    l2 /= f32(MS_DIRECTIONS);
    f /= f32(MS_DIRECTIONS);
    var series = vec3(1.0);
    if orders >= 255u {
        series = 1.0 / max(1.0 - f, vec3(1e-6));
    } else {
        var term = vec3(1.0);
        for (var n = 1u; n < orders; n++) {
            term *= f;
            series += term;
        }
    }
    textureStore(multiple_scattering_table, id.xy, nearest_f16(vec4(l2 * series, 1.0)));
}
