// The table-driven march of the sky-view and aerial-perspective tables: each step adds the
// single scattering of sunlight (phase-weighted, dimmed by the transmittance table's
// transmittance to the sun) and the multiple-scattering table's psi_ms times the
// scattering, integrated in closed form over the step against the view ray's transmittance
// (atmosphere/common.wgsl's march_step_at: each density exponential within the step, the
// sunlight and psi_ms looked up at the step's weighted centre). A ray is cut where it
// enters and leaves the planet's shadow (common.wgsl's shadow_interval): its lit pieces
// share the march's steps and look up the sun; the shadowed piece, where only psi_ms and the
// transmittance matter, takes half as many steps again (at least 2; fewer leave the
// transmittance to the lit part beyond it a few percent off on rays near the horizon) and
// never looks up the sun. The including shader declares `atmosphere`, `sun`,
// `transmittance_table`, `multiple_scattering_table` (texture_2d<f32>) and `linear_clamp`.
#include "atmosphere/transmittance_lookup.wgsl"
#include "atmosphere/multiple_scattering_lookup.wgsl"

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

// What a march carries: radiance in-scattered so far, its single-scattering part, and the
// transmittance to the step.
struct Inscatter {
    radiance: vec3<f32>,
    single: vec3<f32>,
    transmittance: vec3<f32>,
}

fn inscatter_start() -> Inscatter {
    return Inscatter(vec3(0.0), vec3(0.0), vec3(1.0));
}

// One step [ta, tb] of the ray; `lit` says whether it lies outside the planet's shadow.
fn march_step(acc: Inscatter, ray: ViewRay, ta: f32, tb: f32, lit: bool) -> Inscatter {
    if tb <= ta {
        return acc;
    }
    let s = march_step_at(ray.h, ray.r, ray.b, ray.r * ray.mu_s, ray.nu, ta, tb);
    let multiple = (s.rayleigh + s.mie) * multiple_scattering(s.h, s.mu_s);
    var single = vec3(0.0);
    if lit {
        single = (s.rayleigh * ray.rayleigh_phase + s.mie * ray.mie_phase)
            * transmittance_to_sun(s.h, s.r, s.mu_s);
    }
    let scale = acc.transmittance * sun.irradiance.rgb;
    var out: Inscatter;
    out.radiance = acc.radiance + scale * (single + multiple);
    out.single = acc.single + scale * single;
    out.transmittance = acc.transmittance * s.transmittance;
    return out;
}

// n steps of the march plan over [t0, t1] (crowded at its lowest point).
fn march_piece(acc_in: Inscatter, ray: ViewRay, t0: f32, t1: f32, n: u32, lit: bool)
    -> Inscatter {
    var acc = acc_in;
    if t1 <= t0 {
        return acc;
    }
    let plan = march_plan(n, t0, t1, clamp(-ray.b, t0, t1), ray.h, ray.r, ray.b);
    for (var i = 0u; i < plan.n; i++) {
        let seg = plan_segment(plan, i);
        acc = march_step(acc, ray, seg.x, seg.y, lit);
    }
    return acc;
}

// The ray's span [t0, t1] with n steps spread over its lit pieces (in proportion to their
// air where there are two, at least 2 each) and max(2, n / 2) more over its shadowed piece.
fn march_ray(acc_in: Inscatter, ray: ViewRay, t0: f32, t1: f32, n: u32) -> Inscatter {
    let cut = cut_by_shadow(t0, t1, shadow_interval(ray.h, ray.r, ray.b, ray.mu_s, ray.nu));
    let steps = lit_steps(cut, n, ray.h, ray.r, ray.b);
    var acc = march_piece(acc_in, ray, cut.before.x, cut.before.y, steps.x, true);
    acc = march_piece(acc, ray, cut.shade.x, cut.shade.y, max(2u, n / 2u), false);
    return march_piece(acc, ray, cut.after.x, cut.after.y, steps.y, true);
}

// `steps` equal steps over [t0, t1].
fn march_equal(acc_in: Inscatter, ray: ViewRay, t0: f32, t1: f32, steps: u32, lit: bool)
    -> Inscatter {
    var acc = acc_in;
    if t1 <= t0 {
        return acc;
    }
    let dt = (t1 - t0) / f32(steps);
    for (var i = 0u; i < steps; i++) {
        acc = march_step(acc, ray, t0 + f32(i) * dt, t0 + f32(i + 1u) * dt, lit);
    }
    return acc;
}

