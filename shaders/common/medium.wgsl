// Phase functions and P_sigma(cos) of the homogeneous medium (crates/passes-scatter/src/phase.rs).
// cos = dot(view direction, direction to the light).
#include "common/scene_types.wgsl"

const PI: f32 = 3.14159265358979;

fn phase_isotropic() -> f32 {
    return 1.0 / (4.0 * PI);
}

fn phase_rayleigh(cos_theta: f32) -> f32 {
    return 3.0 / (16.0 * PI) * (1.0 + cos_theta * cos_theta);
}

fn phase_henyey_greenstein(g: f32, cos_theta: f32) -> f32 {
    let d = max(1.0 + g * g - 2.0 * g * cos_theta, 1e-12);
    return (1.0 - g * g) / (4.0 * PI * d * sqrt(d));
}

fn phase_cornette_shanks(g: f32, cos_theta: f32) -> f32 {
    let d = max(1.0 + g * g - 2.0 * g * cos_theta, 1e-12);
    return 3.0 * (1.0 - g * g) / (8.0 * PI * (2.0 + g * g)) * (1.0 + cos_theta * cos_theta) / (d * sqrt(d));
}

fn phase_mie(m: Medium, cos_theta: f32) -> f32 {
    let g = m.mie.z;
    switch m.phase.x {
        case PHASE_HENYEY_GREENSTEIN: {
            return phase_henyey_greenstein(g, cos_theta);
        }
        case PHASE_CORNETTE_SHANKS: {
            return phase_cornette_shanks(g, cos_theta);
        }
        default: {
            return phase_isotropic();
        }
    }
}

// beta_R p_R(cos) + beta_M p_M(cos), per channel.
fn p_sigma(m: Medium, cos_theta: f32) -> vec3<f32> {
    return m.rayleigh.xyz * phase_rayleigh(cos_theta) + vec3(m.mie.x * phase_mie(m, cos_theta));
}

// exp(-beta_ext s).
fn transmittance(m: Medium, s: f32) -> vec3<f32> {
    return exp(-m.extinction.xyz * s);
}

// (exp(-beta a) - exp(-beta b)) / beta per channel, tending to b - a as beta -> 0.
fn attenuated_length(beta: vec3<f32>, a: f32, b: f32) -> vec3<f32> {
    let len = b - a;
    let x = beta * len;
    let series = len * (1.0 - 0.5 * x);
    let exact = (exp(-beta * a) - exp(-beta * b)) / max(beta, vec3(1e-30));
    return select(exact, exp(-beta * a) * series, x < vec3(1e-4));
}
