//! A scene's planet atmosphere, the second kind of medium: the planet, where the scene's
//! origin stands on it, and the sun's path that the time of day moves the light along.

use crate::checker::Checker;
use crate::file_atmosphere::{AtmosphereDesc, PlanetDesc};
use crate::light::{Light, LightKind};
pub use crate::sun_path::SunPath;
use epigraph_atmosphere::{Atmosphere, AtmosphereUniform, Profile, SunUniform};
use glam::DVec3;

/// The checked `atmosphere` of a scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SceneAtmosphere {
    /// The planet and its air; its sun irradiance is the scene's light's.
    pub planet: Atmosphere,
    /// The sun's day.
    pub sun_path: SunPath,
    /// Hours after midnight, when the time of day places the sun.
    pub time_of_day: Option<f64>,
    /// Height of the scene's origin above the ground, metres.
    pub origin_height: f64,
}

impl SceneAtmosphere {
    /// Points the sun `light` (directional) along the path at `hours` and records the time.
    pub fn set_time_of_day(&mut self, light: &mut Light, hours: f64) {
        self.time_of_day = Some(hours);
        if let LightKind::Directional { direction, .. } = &mut light.kind {
            *direction = -self.sun_path.towards_sun(hours);
        }
    }
}

impl Checker<'_> {
    /// Checks `atmosphere`, each value at its field.
    pub(crate) fn atmosphere(&mut self, d: &AtmosphereDesc) -> SceneAtmosphere {
        let mut a = match d.planet {
            PlanetDesc::Earth => Atmosphere::earth(),
            PlanetDesc::Synthetic => Atmosphere::synthetic(),
        };
        if let Some(r) = d.ground_radius {
            a.ground_radius = self.field("ground_radius", |c| c.length(r));
        }
        if let Some(r) = d.top_radius {
            a.top_radius = self.field("top_radius", |c| c.length(r));
        }
        if a.top_radius <= a.ground_radius {
            let field = if d.top_radius.is_some() {
                "top_radius"
            } else {
                "ground_radius"
            };
            self.fail_at(
                &[field],
                format!(
                    "the top of the atmosphere ({} m) must lie above the ground ({} m)",
                    a.top_radius, a.ground_radius
                ),
            );
        }
        if let Some(v) = d.rayleigh {
            a.rayleigh = self.field("rayleigh", |c| c.coefficient_rgb(v));
        }
        if let Some(h) = d.rayleigh_scale_height {
            a.rayleigh_profile = Profile::Exponential {
                scale_height: self.field("rayleigh_scale_height", |c| c.length(h)),
            };
        }
        if let Some(v) = d.mie_scattering {
            a.mie_scattering = self.field("mie_scattering", |c| c.coefficient(v));
        }
        if let Some(v) = d.mie_extinction {
            a.mie_extinction = self.field("mie_extinction", |c| c.coefficient(v));
        }
        if a.mie_extinction < a.mie_scattering {
            self.fail_at(
                &["mie_extinction"],
                format!(
                    "Mie extinction {} per m is less than its scattering {} per m (extinction \
                     is scattering plus absorption)",
                    a.mie_extinction, a.mie_scattering
                ),
            );
        }
        if let Some(h) = d.mie_scale_height {
            a.mie_profile = Profile::Exponential {
                scale_height: self.field("mie_scale_height", |c| c.length(h)),
            };
        }
        if let Some(g) = d.mie_g {
            a.mie_g = self.field("mie_g", |c| c.asymmetry(g));
        }
        if let Some(v) = d.ozone {
            a.ozone = self.field("ozone", |c| c.coefficient_rgb(v));
        }
        if let Some([bottom, peak, top]) = d.ozone_tent {
            self.field("ozone_tent", |c| {
                if !(bottom >= 0.0 && bottom < peak && peak < top && top.is_finite()) {
                    c.fail(format!(
                        "[{bottom}, {peak}, {top}]: the tent's heights must rise: 0 <= bottom < \
                         peak < top"
                    ));
                }
            });
            a.ozone_profile = Profile::Tent { bottom, peak, top };
        }
        if a.ozone == DVec3::ZERO {
            a.ozone_profile = Profile::None;
        }
        if let Some(v) = d.ground_albedo {
            a.ground_albedo = self.field("ground_albedo", |c| c.albedo(v));
        }
        if let Some(deg) = d.sun_angular_radius {
            a.sun_angular_radius = self.field("sun_angular_radius", |c| c.angle(deg, 45.0));
        }
        let degrees = |c: &mut Self, name: &str, v: Option<f64>, default: f64, max: f64| {
            let v = v.unwrap_or(default);
            c.field(name, |c| {
                if !(-max..=max).contains(&v) {
                    c.fail(format!("{v} degrees must be in [-{max}, {max}]"));
                }
            });
            v.to_radians()
        };
        let latitude = degrees(self, "latitude", d.latitude, 40.0, 90.0);
        let declination = degrees(self, "declination", d.declination, 10.0, 23.44);
        if let Some(t) = d.time_of_day {
            self.field("time_of_day", |c| {
                if !(0.0..=24.0).contains(&t) {
                    c.fail(format!("{t} hours must be in [0, 24]"));
                }
            });
        }
        let origin_height = match d.origin_height {
            Some(h) => self.field("origin_height", |c| {
                if !(h >= 0.0 && h < a.thickness()) {
                    c.fail(format!(
                        "{h} m: the origin must stand on the ground or in the air, below the \
                         top of the atmosphere ({} m up)",
                        a.thickness()
                    ));
                }
                h
            }),
            None => 0.0,
        };
        SceneAtmosphere {
            planet: a,
            sun_path: SunPath {
                latitude,
                declination,
            },
            time_of_day: d.time_of_day,
            origin_height,
        }
    }
}

/// The `atmosphere` and `sun` blocks of `scene`, when its medium is an atmosphere: the sun
/// along the reverse of its light's direction with the light's radiance as its irradiance,
/// the world in metres.
pub fn atmosphere_uniforms(
    scene: &crate::Scene,
    sampling: &epigraph_atmosphere::Sampling,
) -> Option<Result<(AtmosphereUniform, SunUniform), String>> {
    let a = scene.atmosphere.as_ref()?;
    let mut planet = a.planet;
    planet.sun_irradiance = scene.light.radiance;
    let sun = SunUniform::new(&planet, -scene.light.kind.axis());
    Some(AtmosphereUniform::new(&planet, sampling, a.origin_height, 1.0).map(|block| (block, sun)))
}
