//! The brightest radiance a frame can form, per channel: the lit surface nearest the light
//! plus the most inscattering a view ray gathers. It must fit the 16-bit radiance targets,
//! and the light's power times colour (and the irradiance the surfaces receive) f32.

use crate::checker::{num, rounded, Checker};
use crate::light::LightKind;
use crate::limits::{F16_MAX, F32_MAX, TABLE_ROWS};
use crate::medium::Medium;
use glam::DVec3;
use std::f64::consts::PI;

/// What the peak depends on besides the light's power.
pub(crate) struct PeakInputs<'a> {
    pub kind: &'a LightKind,
    pub color: DVec3,
    pub medium: &'a Medium,
    /// The camera's tracing distance.
    pub far: f64,
    /// Largest albedo of any primitive, per channel (zero without primitives).
    pub albedo: DVec3,
    /// Distance from a point or spot light to the nearest primitive.
    pub nearest: f64,
    pub ambient: f64,
}

/// Per unit power: (radiance a pixel can reach, irradiance a surface can receive), per channel.
fn per_unit_power(s: &PeakInputs) -> (DVec3, DVec3) {
    let beta = s.medium.extinction();
    let (surface, irradiance, inscatter) = match s.kind {
        // (1 - e^(-beta far)) / beta of the light's phase-weighted scattering, no falloff.
        LightKind::Directional { .. } => {
            let path = beta.to_array().map(|b| {
                if b > 0.0 {
                    -(-b * s.far).exp_m1() / b
                } else {
                    s.far
                }
            });
            (
                DVec3::splat(1.0 / PI),
                DVec3::ONE,
                s.medium.max_phase_scattering() * DVec3::from_array(path),
            )
        }
        // Inverse square at the nearest surface. Along a ray at h from the light, ds / r^2 is
        // dtheta / h over the scattering angle, so the inscattering is at most e^(-beta h) / h
        // times the angle integral of the phase-weighted scattering; the table's first row h0
        // is the smallest h it resolves.
        _ => {
            let d = s.nearest;
            let falloff = if d.is_finite() {
                (-beta * d).exp() / (d * d)
            } else {
                DVec3::ZERO
            };
            let h0 = s.far / TABLE_ROWS;
            let table = (-beta * h0).exp() / h0;
            let inscatter = s.medium.angle_integral_scattering() * table;
            (falloff / PI, falloff, inscatter)
        }
    };
    let radiance = s.color * (s.albedo * surface + inscatter);
    (radiance, s.color * irradiance)
}

/// Reports an ambient factor beyond what the frame holds (at `ambient`); whether it fits.
pub(crate) fn check_ambient(c: &mut Checker, albedo: DVec3, ambient: f64) -> bool {
    let ambient_limit = (F16_MAX / albedo.max_element()).min(F32_MAX);
    if ambient <= ambient_limit {
        return true;
    }
    let why = if ambient_limit < F32_MAX {
        format!(
            "albedo times ambient exceeds {}, the largest 16-bit float",
            num(F16_MAX)
        )
    } else {
        "beyond it f32 overflows".to_owned()
    };
    c.fail_at(
        &["ambient"],
        format!(
            "{} is outside the range the GPU can hold (at most {}: {why})",
            num(ambient),
            rounded(ambient_limit, false),
        ),
    );
    false
}

/// Reports a light power (at `power_path`) beyond what the frame holds, for an ambient that
/// fits ([`check_ambient`]). Each light is checked alone: its peaks lie where it is nearest.
pub(crate) fn check_peak(c: &mut Checker, s: &PeakInputs, power: f64, power_path: &[&str]) {
    let fixed = s.albedo * s.ambient;
    let (radiance, irradiance) = per_unit_power(s);
    let limit = |capacity: DVec3, per_unit: DVec3| -> f64 {
        (0..3)
            .filter(|&i| per_unit[i] > 0.0)
            .map(|i| capacity[i] / per_unit[i])
            .fold(f64::INFINITY, f64::min)
    };
    let f16 = limit(DVec3::splat(F16_MAX) - fixed, radiance);
    let f32_colour = limit(DVec3::splat(F32_MAX), s.color);
    let f32_surface = limit(DVec3::splat(F32_MAX), irradiance);
    let (at_most, why) = if f16 <= f32_colour.min(f32_surface) {
        (
            f16,
            format!(
                "beyond it this scene's radiance exceeds {}, the largest 16-bit float",
                num(F16_MAX)
            ),
        )
    } else if f32_colour <= f32_surface {
        (
            f32_colour,
            "times the colour it would exceed f32".to_owned(),
        )
    } else {
        (
            f32_surface,
            "the nearest surface's irradiance would exceed f32".to_owned(),
        )
    };
    if power > at_most {
        c.fail_at(
            power_path,
            format!(
                "{} is outside the range the GPU can hold (at most {}: {why})",
                num(power),
                rounded(at_most, false)
            ),
        );
    }
}
