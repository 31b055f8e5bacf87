// Multiple-scattering table (Hillaire 2020, section 5.5): texel (i, j) of N x N holds
// psi_ms, the radiance per unit sun irradiance that every order of scattering past the
// first sends into a point, already averaged over directions (an isotropic phase), so that
// the sky passes add scattering(x) * psi_ms * E_sun. Parameterisation with the texel
// centres at the ends: mu_s = -1 + 2 i / (N - 1) (the sun's zenith cosine) across,
// h = (top - ground) j / (N - 1) down. For each texel, 64 directions of a spherical
// Fibonacci set (equal weights) are marched to the top or the ground, MS_STEPS (32) steps of
// atmosphere/common.wgsl's march plan over the parts outside the planet's shadow
// (common.wgsl's shadow_interval) and half as many over the part in it, each step as
// common.wgsl's march_step_at:
//   L2 = mean over directions of the single scattering arriving from them (each phase
//        function at the angle between the direction and the sun, its weights over the 64
//        directions normalised to sum to its integral, 1: Mie's forward peak is narrower
//        than their spacing), plus the lit Lambertian ground (albedo / pi) where the ray
//        ends on it: the first-order radiance from every direction, averaged, which the
//        isotropic phase then scatters once more;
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

// What one direction's march gathers.
struct MsRay {
    transmittance: vec3<f32>,
    // Single scattering towards the texel's point, per unit sun irradiance.
    single: vec3<f32>,
    // The scattering integrated against the transmittance.
    once_more: vec3<f32>,
}

// n plan steps over the piece [t0, t1] of the ray from (h, r, b = r mu), the sun at zenith
// cosine mu_s there and nu = cos(ray, sun), with the phase functions' weights `phase`
// (Rayleigh, Mie); `lit` says whether the piece is outside the planet's shadow.
fn ms_piece(acc: MsRay, h: f32, r: f32, b: f32, mu_s: f32, nu: f32, phase: vec2<f32>,
            t0: f32, t1: f32, n: u32, lit: bool) -> MsRay {
    var out = acc;
    if t1 <= t0 {
        return out;
    }
    let plan = march_plan(n, t0, t1, clamp(-b, t0, t1), h, r, b);
    for (var i = 0u; i < plan.n; i++) {
        let seg = plan_segment(plan, i);
        let s = march_step_at(h, r, b, r * mu_s, nu, seg.x, seg.y);
        if lit {
            out.single += out.transmittance * (s.rayleigh * phase.x + s.mie * phase.y)
                * transmittance_to_sun(s.h, s.r, s.mu_s);
        }
        out.once_more += out.transmittance * (s.rayleigh + s.mie);
        out.transmittance *= s.transmittance;
    }
    return out;
}

// Zenith cosine of direction k of the Fibonacci set, and its cosine with the sun at zenith
// cosine mu_s (sin_s its sine): direction (sin cos phi, mu, sin sin phi) with y up, the sun
// (sin_s, mu_s, 0).
fn direction_mu(k: u32) -> f32 {
    return 1.0 - (2.0 * f32(k) + 1.0) / f32(MS_DIRECTIONS);
}

fn direction_nu(k: u32, mu_s: f32, sin_s: f32) -> f32 {
    let mu = direction_mu(k);
    let sin_v = sqrt(max(1.0 - mu * mu, 0.0));
    return sin_v * cos(GOLDEN_ANGLE * f32(k)) * sin_s + mu * mu_s;
}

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
    // The phase functions' means over the directions, which should be 1 / (4 pi).
    var phase_mean = vec2(0.0);
    for (var k = 0u; k < MS_DIRECTIONS; k++) {
        let nu = direction_nu(k, mu_s, sin_s);
        phase_mean += vec2(rayleigh_phase(nu), mie_phase(nu)) / f32(MS_DIRECTIONS);
    }
    let phase_scale = 1.0 / (4.0 * ATMOSPHERE_PI * max(phase_mean, vec2(1e-30)));
    var l2 = vec3(0.0);
    var f = vec3(0.0);
    for (var k = 0u; k < MS_DIRECTIONS; k++) {
        let mu = direction_mu(k);
        let nu = direction_nu(k, mu_s, sin_s);
        let phase = vec2(rayleigh_phase(nu), mie_phase(nu)) * phase_scale;
        let b = r * mu;
        let span = atmosphere_span(h, r, b);
        let cut = cut_by_shadow(span.x, span.y, shadow_interval(h, r, b, mu_s, nu));
        let steps = lit_steps(cut, MS_STEPS, h, r, b);
        var m = MsRay(vec3(1.0), vec3(0.0), vec3(0.0));
        m = ms_piece(m, h, r, b, mu_s, nu, phase, cut.before.x, cut.before.y, steps.x, true);
        m = ms_piece(m, h, r, b, mu_s, nu, phase, cut.shade.x, cut.shade.y,
                     max(2u, MS_STEPS / 2u), false);
        m = ms_piece(m, h, r, b, mu_s, nu, phase, cut.after.x, cut.after.y, steps.y, true);
        if span.z == 1.0 {
            // The ground at the ray's end, lit by the sun at its own zenith cosine.
            let mu_g = clamp((r * mu_s + span.y * nu) / rg, -1.0, 1.0);
            let sun = transmittance_to_sun(0.0, rg, mu_g);
            m.single += m.transmittance * sun * max(mu_g, 0.0) * atmosphere.ground_albedo.rgb
                / ATMOSPHERE_PI;
        }
        l2 += m.single;
        f += m.once_more;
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
