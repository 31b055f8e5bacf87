//! What a stability case must stay within, per quality profile.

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
