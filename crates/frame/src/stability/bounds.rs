//! What a stability case must stay within, per quality profile and per method, and for the
//! outdoor cases.

use super::cases::Case;
use super::outdoor_cases::OUTDOOR_CASES;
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

/// The largest error an outdoor case ([`OUTDOOR_CASES`]) may show, whatever the profile's
/// bound. Measured on the valley at 96 x 54 (`lavapipe` profile, 7 positions a case): the
/// good rows read at most 0.0046 (`outdoor_sun_behind_the_camera` after the move; the
/// graphs and shaders of commit cbfc032), and at most 0.0115 with the outdoor passes of
/// commit 510079b; at 256 x 144 at most 0.0023 (0.0035 at 510079b). The profiles' 0.05 to
/// 0.08 were set where the indoor cases reach 0.03; outdoors they pass the outdoor passes
/// with their refinement off (`refine_threshold` and `inscatter_threshold` 1e9: the slices
/// interpolate across the towers' and the ridges' silhouettes against the bright sky), which
/// read 0.028 to 0.070 on the same sweeps (0.029 to 0.150 at 510079b, its depth refinement
/// off). 0.02 holds every good row of both versions and fails every defective one.
pub const OUTDOOR_ERROR: f64 = 0.02;

/// Whether `case` is one of the [`OUTDOOR_CASES`].
pub fn is_outdoor(case: &Case) -> bool {
    OUTDOOR_CASES.iter().any(|c| c.name == case.name)
}

/// The bounds `case` is held to under `bounds` (the variant's at its profile, or the command
/// line's): those, with an outdoor case's error at most [`OUTDOOR_ERROR`]. The temporal bound
/// stays the profile's: the good outdoor rows reach 1.27 and the same defect's 4.8 (the sun
/// behind the camera) and 3.5 (the shaft across a split), past the loosest profile's 3.
pub fn for_case(case: &Case, bounds: Bounds) -> Bounds {
    if is_outdoor(case) {
        Bounds {
            error: bounds.error.min(OUTDOOR_ERROR),
            ..bounds
        }
    } else {
        bounds
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stability::CASES;

    #[test]
    fn outdoor_cases_are_held_to_the_tighter_error() {
        let profile = for_profile("lavapipe");
        for case in CASES {
            assert_eq!(for_case(case, profile), profile, "{}", case.name);
        }
        for case in OUTDOOR_CASES {
            let b = for_case(case, profile);
            assert_eq!((b.error, b.temporal), (OUTDOOR_ERROR, profile.temporal));
            // A tighter bound from the command line stays.
            let tight = Bounds {
                error: 1e-6,
                temporal: 0.5,
            };
            assert_eq!(for_case(case, tight), tight);
        }
    }
}
