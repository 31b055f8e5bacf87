// The sun's single scattering along an outdoor ray (outdoor_ray.wgsl), unshadowed, as a
// cumulative integral F(t) = int_0^t (sigma_R p_R + sigma_M p_M) T_sun T_view ds that any
// piece of the ray reads as F(b) - F(a). Shadows only gate which pieces count: the
// transmittance to the camera does not depend on them, so the march sums (F(b) - F(a)) over
// lit pieces. F is held over the part of the ray the cascades can shadow, [0, reach], at
// OUTDOOR_KNOTS + 1 knots crowded towards the camera (t_i = reach (i / K)^2, where the
// shafts are shortest), each interval integrated in closed form (atmosphere/common.wgsl's
// march_step_at, the sunlight at its weighted centre from the transmittance table); between
// knots the integrand is taken as the exponential through its values at both ends, so a
// piece of an interval reads exactly the share such an integrand puts there. The rest of
// the ray, which no cascade shadows, is a total alone: TAIL_STEPS steps of the sky's march
// plan (crowded where the air is densest), as the sky-view table marches its rays. The including shader declares what outdoor_ray.wgsl needs and
// `multiple_scattering_table`.
#include "epipolar/outdoor_ray.wgsl"
#include "atmosphere/multiple_scattering_lookup.wgsl"

// 32 knots and 24 tail steps gave the same images within 0.7 dB (tests/outdoor_vs_brute_force.rs)
// at 1.4 times the march's time (docs/changelog.md, outdoor light shafts).
const OUTDOOR_KNOTS: u32 = 16u;
const TAIL_STEPS: u32 = 12u;

// Where the ray's rgb integrand is followed: F and the integrand at every knot.
var<private> knot_f: array<vec3<f32>, 17>;
var<private> knot_g: array<vec3<f32>, 17>;

// Where the knots end: the shadowed part of the ray, [0, reach].
var<private> knots_reach: f32;

fn knot_t(i: u32) -> f32 {
    let u = f32(i) / f32(OUTDOOR_KNOTS);
    return knots_reach * u * u;
}

// The phase-weighted scattering times the sunlight at distance t (no view transmittance).
fn sun_source(ray: OutdoorRay, t: f32) -> vec3<f32> {
    let h = max(height_along(ray.eye.h, ray.eye.r, ray.b, t), 0.0);
    let r = ground_radius() + h;
    let mu_s = clamp((ray.eye.r * ray.eye.mu_s + t * ray.nu) / r, -1.0, 1.0);
    let d = densities(h);
    let scatter = rayleigh_scattering_of(d) * rayleigh_phase(ray.nu)
        + mie_scattering_of(d) * mie_phase(ray.nu);
    return scatter * transmittance_to_sun(h, r, mu_s);
}

// What a whole ray gathers besides its shadowed single scattering: the transmittance to its
// end and the orders past the first, which no shadow map gates (the sky's light scattered
// again reaches a shadowed point from every side).
// The ray's single scattering past the knots (`tail`, lit throughout), its orders past the
// first over its whole length (which no shadow map gates: the sky's light scattered again
// reaches a shadowed point from every side) and the transmittance to its end.
struct RayTotals {
    tail: vec3<f32>,
    multiple: vec3<f32>,
    transmittance: vec3<f32>,
}

// One closed-form step [ta, tb] added to `acc` (x = single, y = multiple, z = transmittance
// so far, unscaled by the sun's irradiance).
fn knot_step(acc: RayTotals, ray: OutdoorRay, ta: f32, tb: f32) -> RayTotals {
    let s = march_step_at(ray.eye.h, ray.eye.r, ray.b, ray.eye.r * ray.eye.mu_s, ray.nu, ta, tb);
    var out = acc;
    out.tail += acc.transmittance * (s.rayleigh * rayleigh_phase(ray.nu) + s.mie * mie_phase(ray.nu))
        * transmittance_to_sun(s.h, s.r, s.mu_s);
    out.multiple += acc.transmittance * (s.rayleigh + s.mie) * multiple_scattering(s.h, s.mu_s);
    out.transmittance *= s.transmittance;
    return out;
}

// Fills the knots of F and the integrand over [0, min(reach, end)] (km); returns the ray's
// totals.
fn build_knots(ray: OutdoorRay, reach: f32) -> RayTotals {
    knots_reach = clamp(reach, 0.0, ray.end);
    var acc = RayTotals(vec3(0.0), vec3(0.0), vec3(1.0));
    knot_f[0] = vec3(0.0);
    knot_g[0] = sun_source(ray, 0.0);
    for (var i = 0u; i < OUTDOOR_KNOTS; i++) {
        acc = knot_step(acc, ray, knot_t(i), knot_t(i + 1u));
        knot_f[i + 1u] = acc.tail * sun.irradiance.rgb;
        knot_g[i + 1u] = sun_source(ray, knot_t(i + 1u)) * acc.transmittance;
    }
    acc.tail = vec3(0.0);
    if ray.end > knots_reach {
        let plan = march_plan(TAIL_STEPS, knots_reach, ray.end,
                              clamp(-ray.b, knots_reach, ray.end), ray.eye.h, ray.eye.r, ray.b);
        for (var i = 0u; i < plan.n; i++) {
            let seg = plan_segment(plan, i);
            acc = knot_step(acc, ray, seg.x, seg.y);
        }
    }
    let irradiance = sun.irradiance.rgb;
    return RayTotals(acc.tail * irradiance, acc.multiple * irradiance, acc.transmittance);
}

// The share of interval [0, 1] up to u that an integrand running exponentially from g0 to
// g1 puts there (u itself where they are equal or either is 0).
fn exponential_share(g0: vec3<f32>, g1: vec3<f32>, u: f32) -> vec3<f32> {
    let ratio = g1 / max(g0, vec3(1.0e-30));
    let flat = (abs(ratio - vec3(1.0)) < vec3(1.0e-3)) | (g0 <= vec3(0.0)) | (g1 <= vec3(0.0));
    let safe = select(ratio, vec3(2.0), flat);
    let share = (pow(safe, vec3(u)) - vec3(1.0)) / (safe - vec3(1.0));
    return select(share, vec3(u), flat);
}

// F(t): the unshadowed single scattering from the camera to distance t (km) along the ray,
// t within the knots (F(reach) past them).
fn cumulative(ray: OutdoorRay, t: f32) -> vec3<f32> {
    if knots_reach <= 0.0 {
        return vec3(0.0);
    }
    let x = sqrt(clamp(t / knots_reach, 0.0, 1.0)) * f32(OUTDOOR_KNOTS);
    let i = min(u32(x), OUTDOOR_KNOTS - 1u);
    let ta = knot_t(i);
    let tb = knot_t(i + 1u);
    let u = clamp((t - ta) / max(tb - ta, 1.0e-30), 0.0, 1.0);
    let share = exponential_share(knot_g[i], knot_g[i + 1u], u);
    return knot_f[i] + (knot_f[i + 1u] - knot_f[i]) * share;
}

// Steps of the coarse unshadowed inscattering below.
const COARSE_STEPS: u32 = 4u;

// The ray's whole unshadowed inscattering (single and multiple, scaled by the sun's
// irradiance) in `steps` steps of the march plan: the coarse value the outdoor refinement
// compares between neighbouring samples, and the scale the interpolation carries the
// marched samples' lit fractions to every sample by (outdoor_march.wgsl,
// interpolate_outdoor.wgsl).
fn unshadowed_total(ray: OutdoorRay, steps: u32) -> vec3<f32> {
    var acc = RayTotals(vec3(0.0), vec3(0.0), vec3(1.0));
    if ray.end <= 0.0 {
        return vec3(0.0);
    }
    let plan = march_plan(steps, 0.0, ray.end, clamp(-ray.b, 0.0, ray.end), ray.eye.h, ray.eye.r,
                          ray.b);
    for (var i = 0u; i < plan.n; i++) {
        let seg = plan_segment(plan, i);
        acc = knot_step(acc, ray, seg.x, seg.y);
    }
    return (acc.tail + acc.multiple) * sun.irradiance.rgb;
}

// Per channel, the part of `coarse` that `value` is (0 where `coarse` is 0).
fn lit_fraction(value: vec3<f32>, coarse: vec3<f32>) -> vec3<f32> {
    return select(vec3(0.0), value / max(coarse, vec3(1.0e-30)), coarse > vec3(0.0));
}
