// The table-driven march of the sky-view and aerial-perspective tables: each step adds the
// single scattering of sunlight (phase-weighted, dimmed by the transmittance table's
// transmittance to the sun) and the multiple-scattering table's psi_ms times the
// scattering, integrated analytically over the step against the view ray's transmittance
// (constant extinction within the step). The including shader declares `atmosphere`,
// `transmittance_table`, `multiple_scattering_table` (texture_2d<f32>) and `linear_clamp`.
#include "atmosphere/transmittance_lookup.wgsl"

// A view ray: its origin's height, radius, b = r mu, the sun's zenith cosine there and the
// cosine between the ray and the sun, with both phase functions at that angle.
struct ViewRay {
    h: f32,
    r: f32,
    b: f32,
    mu_s: f32,
    nu: f32,
    rayleigh_phase: f32,
    mie_phase: f32,
}

fn view_ray(h: f32, r: f32, mu: f32, mu_s: f32, nu: f32) -> ViewRay {
    return ViewRay(h, r, r * mu, mu_s, nu, rayleigh_phase(nu), mie_phase(nu));
}

// What a march carries: radiance in-scattered so far and the transmittance to the step.
struct Inscatter {
    radiance: vec3<f32>,
    transmittance: vec3<f32>,
}

fn multiple_scattering(h: f32, mu_s: f32) -> vec3<f32> {
    let unit = multiple_scattering_unit(h, mu_s);
    let size = textureDimensions(multiple_scattering_table);
    let uv = vec2(unit_to_texture(unit.x, size.x), unit_to_texture(unit.y, size.y));
    return textureSampleLevel(multiple_scattering_table, linear_clamp, uv, 0.0).rgb;
}

// One step [ta, tb] of the ray, sampled at its middle.
fn march_step(acc: Inscatter, ray: ViewRay, ta: f32, tb: f32) -> Inscatter {
    let dt = tb - ta;
    if dt <= 0.0 {
        return acc;
    }
    let t = 0.5 * (ta + tb);
    let h = max(height_along(ray.h, ray.r, ray.b, t), 0.0);
    let r = ground_radius() + h;
    let mu_s = clamp((ray.r * ray.mu_s + t * ray.nu) / r, -1.0, 1.0);
    let d = densities(h);
    let rayleigh = rayleigh_scattering_of(d);
    let mie = mie_scattering_of(d);
    let sigma = extinction_of(d);
    let to_sun = transmittance_to_sun(h, r, mu_s);
    let source = (rayleigh * ray.rayleigh_phase + mie * ray.mie_phase) * to_sun
        + (rayleigh + mie) * multiple_scattering(h, mu_s);
    var out: Inscatter;
    out.radiance = acc.radiance + acc.transmittance * source * sun.irradiance.rgb
        * (dt * one_minus_exp_over(sigma * dt));
    out.transmittance = acc.transmittance * exp(-sigma * dt);
    return out;
}
