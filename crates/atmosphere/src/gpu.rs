//! The atmosphere's GPU blocks, laid out like `shaders/common/atmosphere_types.wgsl`: lengths
//! in kilometres and coefficients per kilometre, the precision f32 keeps at a planet's radius.
//! The sun has a block of its own, so that the tables blind to it are not rebuilt as it moves.

use crate::planet::{Atmosphere, Profile};
use bytemuck::{Pod, Zeroable};
use glam::{DVec3, UVec4, Vec4};

/// What the tables and the sky passes sample, beside the atmosphere itself.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampling {
    /// Scattering orders beyond the first the tables add: 0 single scattering alone, 1 the
    /// second order alone, [`Sampling::ALL_ORDERS`] the whole series.
    pub extra_orders: u32,
    /// Steps along each sky-view and aerial-perspective ray.
    pub sky_samples: u32,
    /// Depth of the aerial-perspective volume, metres.
    pub aerial_depth: f64,
    /// Steps along each ray of the brute-force sky.
    pub brute_samples: u32,
}

impl Sampling {
    /// Every order of the multiple-scattering series.
    pub const ALL_ORDERS: u32 = 255;
}

impl Default for Sampling {
    /// The published technique's counts: 30 steps a ray, a 32 km aerial-perspective volume.
    fn default() -> Sampling {
        Sampling {
            extra_orders: Sampling::ALL_ORDERS,
            sky_samples: 30,
            aerial_depth: 32_000.0,
            brute_samples: 256,
        }
    }
}

/// WGSL `Atmosphere`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct AtmosphereUniform {
    /// x ground radius, y top radius (km), z sun angular radius (rad), w its cosine.
    pub radii: Vec4,
    /// rgb Rayleigh scattering at the ground (/km), w inverse scale height (/km, 0 constant).
    pub rayleigh: Vec4,
    /// x Mie scattering, y Mie absorption (/km), z inverse scale height (/km), w phase g.
    pub mie: Vec4,
    /// rgb ozone absorption at the tent's peak (/km), w = 1 with ozone.
    pub ozone: Vec4,
    /// Ozone tent: x bottom, y peak, z top (km), w = 0.
    pub ozone_tent: Vec4,
    /// rgb ground albedo.
    pub ground_albedo: Vec4,
    /// xyz the world origin in planet space (km), w km per world unit.
    pub origin: Vec4,
    /// x extra orders, y sky samples, z aerial-perspective depth (km, as f32 bits), w brute
    /// samples.
    pub counts: UVec4,
}

/// Inverse scale height per kilometre of an exponential or constant profile; the GPU tables
/// know only these two shapes for Rayleigh and Mie.
fn inverse_scale_height_km(profile: Profile) -> Result<f32, String> {
    match profile {
        Profile::Exponential { scale_height } => Ok((1000.0 / scale_height) as f32),
        Profile::Constant | Profile::None => Ok(0.0),
        Profile::Tent { .. } => Err("the GPU tables take Rayleigh and Mie as exponential or \
                                     constant profiles, not a tent"
            .into()),
    }
}

fn km(v: DVec3, w: f32) -> Vec4 {
    (v * 1000.0).as_vec3().extend(w)
}

impl AtmosphereUniform {
    /// The block for `atmosphere`, the world origin `origin_height` metres above the ground
    /// and world units of `metres_per_unit`.
    pub fn new(
        atmosphere: &Atmosphere,
        sampling: &Sampling,
        origin_height: f64,
        metres_per_unit: f64,
    ) -> Result<AtmosphereUniform, String> {
        let a = atmosphere;
        let rayleigh_profile = if a.rayleigh_profile == Profile::None {
            DVec3::ZERO
        } else {
            a.rayleigh
        };
        let (mie_s, mie_e) = if a.mie_profile == Profile::None {
            (0.0, 0.0)
        } else {
            (a.mie_scattering, a.mie_extinction)
        };
        let (ozone, tent) = match a.ozone_profile {
            Profile::Tent { bottom, peak, top } => (
                km(a.ozone, 1.0),
                Vec4::new(
                    (bottom / 1000.0) as f32,
                    (peak / 1000.0) as f32,
                    (top / 1000.0) as f32,
                    0.0,
                ),
            ),
            Profile::None => (Vec4::ZERO, Vec4::ZERO),
            _ => return Err("the GPU tables take ozone as a tent".into()),
        };
        Ok(AtmosphereUniform {
            radii: Vec4::new(
                (a.ground_radius / 1000.0) as f32,
                (a.top_radius / 1000.0) as f32,
                a.sun_angular_radius as f32,
                a.sun_angular_radius.cos() as f32,
            ),
            rayleigh: km(
                rayleigh_profile,
                inverse_scale_height_km(a.rayleigh_profile)?,
            ),
            mie: Vec4::new(
                (mie_s * 1000.0) as f32,
                ((mie_e - mie_s) * 1000.0) as f32,
                inverse_scale_height_km(a.mie_profile)?,
                a.mie_g as f32,
            ),
            ozone,
            ozone_tent: tent,
            ground_albedo: a.ground_albedo.as_vec3().extend(0.0),
            origin: Vec4::new(
                0.0,
                ((a.ground_radius + origin_height) / 1000.0) as f32,
                0.0,
                (metres_per_unit / 1000.0) as f32,
            ),
            counts: UVec4::new(
                sampling.extra_orders,
                sampling.sky_samples,
                ((sampling.aerial_depth / 1000.0) as f32).to_bits(),
                sampling.brute_samples,
            ),
        })
    }
}

/// WGSL `Sun`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct SunUniform {
    /// xyz unit direction towards the sun (world), w = 0.
    pub direction: Vec4,
    /// rgb irradiance at the top of the atmosphere, w = 0.
    pub irradiance: Vec4,
}

impl SunUniform {
    /// The sun towards `direction` (world; normalised here) with `atmosphere`'s irradiance.
    pub fn new(atmosphere: &Atmosphere, direction: DVec3) -> SunUniform {
        SunUniform {
            direction: direction.normalize().as_vec3().extend(0.0),
            irradiance: atmosphere.sun_irradiance.as_vec3().extend(0.0),
        }
    }
}
