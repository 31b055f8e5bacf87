// A view ray through a planet's atmosphere for the outdoor epipolar passes: its span in
// kilometres (to the surface it meets, or for the sky to the top of the atmosphere or the
// planet's ground) and the sun's single scattering along it, unshadowed, as a cumulative
// integral F(t) = int_0^t (sigma_R p_R + sigma_M p_M) T_sun T_view ds that any piece of the
// ray reads as F(b) - F(a). Shadows only gate which pieces count: the transmittance to the
// camera does not depend on them, so the march sums (F(b) - F(a)) over lit pieces.
// F is held at OUTDOOR_KNOTS + 1 knots crowded towards the camera (t_i = t_end (i / K)^2,
// where the cascades and their shafts are), each interval integrated in closed form
// (atmosphere/common.wgsl's march_step_at, the sunlight at its weighted centre from the
// transmittance table); between knots the integrand is taken as the exponential through
// its values at both ends, so a piece of an interval reads exactly the share such an
// integrand puts there. The including shader declares `camera` (epipolar/common.wgsl),
// `atmosphere`, `sun`, `transmittance_table` and `linear_clamp`.
#include "atmosphere/transmittance_lookup.wgsl"
#include "atmosphere/view.wgsl"

const OUTDOOR_KNOTS: u32 = 32u;

// Where the ray's rgb integrand is followed: F and the integrand at every knot.
var<private> knot_f: array<vec3<f32>, 33>;
var<private> knot_g: array<vec3<f32>, 33>;

struct OutdoorRay {
    // World origin and unit direction; km per world unit.
    origin: vec3<f32>,
    dir: vec3<f32>,
    // The eye in planet space and the ray's b = r mu, nu = cos(ray, sun).
    eye: Eye,
    b: f32,
    nu: f32,
    // Span in km from the camera: [0, end]; `sky` where it meets no surface.
    end: f32,
    sky: bool,
    // World distance per km along the ray.
    world_per_km: f32,
}

// The ray towards NDC `ndc` that meets the scene at camera z `z` (world units; the far
// plane's z or more: the sky).
fn outdoor_ray(ndc: vec2<f32>, z: f32) -> OutdoorRay {
    let p = camera.inv_view_proj * vec4(ndc, 0.5, 1.0);
    var ray: OutdoorRay;
    ray.origin = camera.position.xyz;
    ray.dir = normalize(p.xyz / p.w - ray.origin);
    ray.eye = sky_view_eye();
    let mu = clamp(dot(ray.dir, ray.eye.up), -1.0, 1.0);
    ray.b = ray.eye.r * mu;
    ray.nu = dot(ray.dir, sun.direction.xyz);
    ray.world_per_km = 1.0 / atmosphere.origin.w;
    let span = atmosphere_span(ray.eye.h, ray.eye.r, ray.b);
    ray.sky = z >= camera.clip.y * (1.0 - 1.0e-5);
    let along = max(dot(ray.dir, camera.forward.xyz), 1.0e-6);
    let surface = z / along * atmosphere.origin.w;
    ray.end = max(select(min(surface, span.y), span.y, ray.sky), 0.0);
    return ray;
}

fn knot_t(ray: OutdoorRay, i: u32) -> f32 {
    let u = f32(i) / f32(OUTDOOR_KNOTS);
    return ray.end * u * u;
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

// Fills the knots of F and the integrand; returns the transmittance to the ray's end.
fn build_knots(ray: OutdoorRay) -> vec3<f32> {
    let phase_r = rayleigh_phase(ray.nu);
    let phase_m = mie_phase(ray.nu);
    var f = vec3(0.0);
    var transmittance = vec3(1.0);
    knot_f[0] = f;
    knot_g[0] = sun_source(ray, 0.0);
    for (var i = 0u; i < OUTDOOR_KNOTS; i++) {
        let ta = knot_t(ray, i);
        let tb = knot_t(ray, i + 1u);
        let s = march_step_at(ray.eye.h, ray.eye.r, ray.b, ray.eye.r * ray.eye.mu_s, ray.nu,
                              ta, tb);
        f += transmittance * (s.rayleigh * phase_r + s.mie * phase_m)
            * transmittance_to_sun(s.h, s.r, s.mu_s);
        transmittance *= s.transmittance;
        knot_f[i + 1u] = f * sun.irradiance.rgb;
        knot_g[i + 1u] = sun_source(ray, tb) * transmittance;
    }
    return transmittance;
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

// F(t): the unshadowed single scattering from the camera to distance t (km) along the ray.
fn cumulative(ray: OutdoorRay, t: f32) -> vec3<f32> {
    if ray.end <= 0.0 {
        return vec3(0.0);
    }
    let x = sqrt(clamp(t / ray.end, 0.0, 1.0)) * f32(OUTDOOR_KNOTS);
    let i = min(u32(x), OUTDOOR_KNOTS - 1u);
    let ta = knot_t(ray, i);
    let tb = knot_t(ray, i + 1u);
    let u = clamp((t - ta) / max(tb - ta, 1.0e-30), 0.0, 1.0);
    let share = exponential_share(knot_g[i], knot_g[i + 1u], u);
    return knot_f[i] + (knot_f[i + 1u] - knot_f[i]) * share;
}

// The sunlight reaching the surface at the ray's end (the light's colour there).
fn sun_at_end(ray: OutdoorRay) -> vec3<f32> {
    let h = max(height_along(ray.eye.h, ray.eye.r, ray.b, ray.end), 0.0);
    let r = ground_radius() + h;
    let mu_s = clamp((ray.eye.r * ray.eye.mu_s + ray.end * ray.nu) / r, -1.0, 1.0);
    return transmittance_to_sun(h, r, mu_s);
}
