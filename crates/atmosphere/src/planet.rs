//! The parameters of a planet's atmosphere: a spherical ground, a top, and the constituents'
//! coefficients with their height profiles. Lengths are metres, coefficients per metre.

use glam::DVec3;

/// How a constituent's density (a factor on its ground-level coefficients) varies with the
/// height h above the ground.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Profile {
    /// exp(-h / scale_height).
    Exponential {
        /// Metres over which the density falls by e.
        scale_height: f64,
    },
    /// 1 at every height.
    Constant,
    /// 0 below `bottom`, rising linearly to 1 at `peak`, falling linearly to 0 at `top`.
    Tent {
        /// Height where the density starts, metres.
        bottom: f64,
        /// Height of density 1, metres.
        peak: f64,
        /// Height where it ends, metres.
        top: f64,
    },
    /// 0 everywhere: the constituent is absent.
    None,
}

impl Profile {
    /// The density factor at height `h` (metres above the ground).
    pub fn density(&self, h: f64) -> f64 {
        match *self {
            Profile::Exponential { scale_height } => (-h / scale_height).exp(),
            Profile::Constant => 1.0,
            Profile::Tent { bottom, peak, top } => {
                if h <= bottom || h >= top {
                    0.0
                } else if h <= peak {
                    (h - bottom) / (peak - bottom)
                } else {
                    (top - h) / (top - peak)
                }
            }
            Profile::None => 0.0,
        }
    }
}

/// A planet's atmosphere. Rayleigh scatters without absorbing; Mie scatters and absorbs
/// (`mie_extinction` >= `mie_scattering`); ozone only absorbs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Atmosphere {
    /// Radius of the ground sphere, metres.
    pub ground_radius: f64,
    /// Radius of the top of the atmosphere, metres (nothing scatters above it).
    pub top_radius: f64,
    /// Rayleigh scattering at the ground, per metre, RGB.
    pub rayleigh: DVec3,
    /// Rayleigh's height profile.
    pub rayleigh_profile: Profile,
    /// Mie scattering at the ground, per metre (grey).
    pub mie_scattering: f64,
    /// Mie extinction at the ground, per metre: scattering plus absorption.
    pub mie_extinction: f64,
    /// Mie's height profile.
    pub mie_profile: Profile,
    /// Asymmetry g of Mie's phase function (Cornette-Shanks), in (-1, 1).
    pub mie_g: f64,
    /// Ozone absorption where its profile is 1, per metre, RGB.
    pub ozone: DVec3,
    /// Ozone's height profile.
    pub ozone_profile: Profile,
    /// Lambertian albedo of the ground, RGB.
    pub ground_albedo: DVec3,
    /// The sun's angular radius, radians.
    pub sun_angular_radius: f64,
    /// The sun's irradiance at the top of the atmosphere, RGB, in the scene's light units.
    pub sun_irradiance: DVec3,
}

impl Atmosphere {
    /// Earth with the published per-metre values: Rayleigh (5.802, 13.558, 33.1)e-6 over an
    /// 8 km scale height, Mie scattering 3.996e-6 and extinction 4.44e-6 over 1.2 km with
    /// g = 0.8, ozone (0.650, 1.881, 0.085)e-6 on a tent from 10 to 40 km peaking at 25 km,
    /// radii 6360 and 6460 km, ground albedo 0.3, the sun 0.2678 degrees across its radius.
    pub fn earth() -> Atmosphere {
        Atmosphere {
            ground_radius: 6_360_000.0,
            top_radius: 6_460_000.0,
            rayleigh: DVec3::new(5.802e-6, 13.558e-6, 33.1e-6),
            rayleigh_profile: Profile::Exponential {
                scale_height: 8_000.0,
            },
            mie_scattering: 3.996e-6,
            mie_extinction: 4.44e-6,
            mie_profile: Profile::Exponential {
                scale_height: 1_200.0,
            },
            mie_g: 0.8,
            ozone: DVec3::new(0.650e-6, 1.881e-6, 0.085e-6),
            ozone_profile: Profile::Tent {
                bottom: 10_000.0,
                peak: 25_000.0,
                top: 40_000.0,
            },
            ground_albedo: DVec3::splat(0.3),
            sun_angular_radius: 0.004_675,
            sun_irradiance: DVec3::splat(1.0),
        }
    }

    /// A small planet whose optical lengths have closed forms: ground 1000 km, top 1500 km,
    /// Rayleigh 0.001 /km over 60 km, Mie scattering 0.0015 /km and extinction 0.002 /km over
    /// 30 km, no ozone, black ground.
    pub fn synthetic() -> Atmosphere {
        Atmosphere {
            ground_radius: 1_000_000.0,
            top_radius: 1_500_000.0,
            rayleigh: DVec3::splat(1e-6),
            rayleigh_profile: Profile::Exponential {
                scale_height: 60_000.0,
            },
            mie_scattering: 1.5e-6,
            mie_extinction: 2e-6,
            mie_profile: Profile::Exponential {
                scale_height: 30_000.0,
            },
            mie_g: 0.8,
            ozone: DVec3::ZERO,
            ozone_profile: Profile::None,
            ground_albedo: DVec3::ZERO,
            sun_angular_radius: 0.004_675,
            sun_irradiance: DVec3::splat(1.0),
        }
    }

    /// Extinction at height `h`, per metre, RGB: Rayleigh + Mie extinction + ozone.
    pub fn extinction(&self, h: f64) -> DVec3 {
        self.rayleigh * self.rayleigh_profile.density(h)
            + DVec3::splat(self.mie_extinction * self.mie_profile.density(h))
            + self.ozone * self.ozone_profile.density(h)
    }

    /// Rayleigh and Mie scattering at height `h`, per metre (Rayleigh RGB, Mie grey).
    pub fn scattering(&self, h: f64) -> (DVec3, f64) {
        (
            self.rayleigh * self.rayleigh_profile.density(h),
            self.mie_scattering * self.mie_profile.density(h),
        )
    }

    /// Height of the atmosphere's top above the ground, metres.
    pub fn thickness(&self) -> f64 {
        self.top_radius - self.ground_radius
    }
}
