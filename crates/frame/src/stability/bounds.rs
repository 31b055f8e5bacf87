//! What a stability case must stay within, per quality profile and per method.

use crate::variant::{Method, Variant};

/// Bounds on a frame's figures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// Largest inscattering RMSE over the brute force's peak.
    pub error: f64,
    /// Largest frame-to-frame change of the variant over the brute force's.
    pub temporal: f64,
}

/// The bounds of profile `name`: denser sampling is held closer to brute force; a profile
/// not listed gets the loosest ones.
pub fn for_profile(name: &str) -> Bounds {
    match name {
        "high_quality" | "gdc2013_high" => Bounds {
            error: 0.05,
            temporal: 2.0,
        },
        "balanced" => Bounds {
            error: 0.06,
            temporal: 2.5,
        },
        _ => Bounds {
            error: 0.08,
            temporal: 3.0,
        },
    }
}

/// The bounds of `variant` at profile `profile`: epipolar sampling and the reference follow
/// [`for_profile`]; the froxel grid and the march have their own, whatever the profile,
/// measured on the suite at 96 x 54 (`lavapipe` profile with `froxel_16x64` or `march_64`,
/// docs/changelog.md "Other methods") and held with margin over the worst row. The froxel grid
/// blurs shadow edges over its cells; the march's fixed steps lengthen with the ray, and at
/// half resolution the upsample takes one neighbour's shaft at silhouettes, which flickers as
/// the camera crosses the spot light's plane.
pub fn for_variant(variant: &Variant, profile: &str) -> Bounds {
    match variant.method {
        Method::BruteForce | Method::Epipolar => for_profile(profile),
        // Worst measured: error 0.061 (sun_through_camera_w0_plane), temporal 3.07
        // (camera_roll_across_the_seam); reprojected, after one jitter period, 0.059 (the
        // same case) and 3.06 (looking_at_the_light).
        Method::Froxel => Bounds {
            error: 0.08,
            temporal: 4.0,
        },
        // Worst measured: error 0.042, temporal 5.86 (both camera_through_light_plane).
        Method::March => Bounds {
            error: 0.06,
            temporal: 8.0,
        },
        // Worst measured: error 0.055, temporal 11.04 (both camera_through_light_plane).
        Method::MarchHalf => Bounds {
            error: 0.08,
            temporal: 15.0,
        },
    }
}
