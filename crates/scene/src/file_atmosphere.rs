//! The scene file's `atmosphere`: a planet's atmosphere as the scene's medium, every field
//! defaulting to the chosen planet's value (Earth unless `planet` says otherwise).

use serde::Deserialize;

/// Which planet the unset fields come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
pub enum PlanetDesc {
    /// Earth's published values (`epigraph_atmosphere::Atmosphere::earth`).
    #[default]
    Earth,
    /// The small planet of closed-form optical lengths (`Atmosphere::synthetic`).
    Synthetic,
}

/// A planet's atmosphere in a scene file; lengths in metres, coefficients per metre.
#[derive(Debug, Clone, PartialEq, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct AtmosphereDesc {
    /// The planet whose values fill the fields left out.
    #[serde(default)]
    pub planet: PlanetDesc,
    /// Radius of the ground sphere.
    #[serde(default)]
    pub ground_radius: Option<f64>,
    /// Radius of the top of the atmosphere, above the ground's.
    #[serde(default)]
    pub top_radius: Option<f64>,
    /// Rayleigh scattering at the ground, RGB.
    #[serde(default)]
    pub rayleigh: Option<[f64; 3]>,
    /// Rayleigh's scale height.
    #[serde(default)]
    pub rayleigh_scale_height: Option<f64>,
    /// Mie scattering at the ground.
    #[serde(default)]
    pub mie_scattering: Option<f64>,
    /// Mie extinction at the ground, at least its scattering.
    #[serde(default)]
    pub mie_extinction: Option<f64>,
    /// Mie's scale height.
    #[serde(default)]
    pub mie_scale_height: Option<f64>,
    /// Mie phase asymmetry (Cornette-Shanks).
    #[serde(default)]
    pub mie_g: Option<f64>,
    /// Ozone absorption at its tent's peak, RGB.
    #[serde(default)]
    pub ozone: Option<[f64; 3]>,
    /// Ozone tent: bottom, peak and top heights.
    #[serde(default)]
    pub ozone_tent: Option<[f64; 3]>,
    /// Lambertian ground albedo, RGB in [0, 1].
    #[serde(default)]
    pub ground_albedo: Option<[f64; 3]>,
    /// The sun's angular radius in degrees.
    #[serde(default)]
    pub sun_angular_radius: Option<f64>,
    /// Hours after midnight, in [0, 24]: the sun's place on its day's path, which replaces
    /// the light's `direction`. Left out, the light's direction stands.
    #[serde(default)]
    pub time_of_day: Option<f64>,
    /// The observer's latitude in degrees, in [-90, 90] (default 40).
    #[serde(default)]
    pub latitude: Option<f64>,
    /// The sun's declination in degrees, in [-23.44, 23.44] (default 10, late April).
    #[serde(default)]
    pub declination: Option<f64>,
    /// Height of the scene's origin above the ground, metres (default 0: the scene's y = 0 is
    /// the ground).
    #[serde(default)]
    pub origin_height: Option<f64>,
}
