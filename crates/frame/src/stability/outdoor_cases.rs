//! The outdoor failure cases: the chapter-scale valley (graphs/scenes/valley.ron) under a
//! planet's atmosphere, its sun's shafts drawn by the outdoor epipolar passes over the
//! cascaded shadow map (graphs/epipolar_outdoor.ron) against their per-pixel brute force.
//! The sun sinks through the horizon, passes over and behind the camera, and the cascades'
//! splits cross a tower and a tower's shaft.

use super::cases::{Case, Sweep, CASES};
use crate::variant::{Method, Variant};
use epigraph_scene::atmosphere::SunPath;
use epigraph_scene::Scene;

/// The outdoor cases, in report order after [`CASES`]. Their geometry (where the splits of
/// the default four cascades fall, what stays on screen) is checked by the module's tests.
pub const OUTDOOR_CASES: &[Case] = &[
    Case {
        name: "outdoor_sun_through_the_horizon",
        item: 10,
        scene: "valley",
        // From 5 degrees up to 1 degree below the horizon, along the evening's path (18:07
        // to 18:39 at latitude 40, declination 10): the long grazing paths through the air,
        // then the planet's shadow over the valley.
        sweep: Sweep::SunElevation {
            from: 5.0,
            to: -1.0,
        },
    },
    Case {
        name: "outdoor_sun_behind_the_camera",
        item: 3,
        scene: "valley",
        // From 80 degrees from the view (over the camera, the epipole far above the screen)
        // to 160 (22 degrees above the horizon behind the camera: the shafts converge on the
        // antisolar point, on screen below the middle).
        sweep: Sweep::SunOverTheCamera {
            from: 80.0,
            to: 160.0,
        },
    },
    Case {
        name: "outdoor_tower_across_the_first_split",
        item: 9,
        scene: "valley",
        // 1040 to 1190 m along the view: the 180 m tower 1.5 km out (view depths 1453 to
        // 1546 m) goes from beyond the first split (387.5 m for four cascades) to in front of
        // it, its silhouette and its shadow drawn from the second cascade, then from both,
        // then from the first.
        sweep: Sweep::CameraAlongView {
            from: 1040.0,
            to: 1190.0,
        },
    },
    Case {
        name: "outdoor_shaft_across_a_split",
        item: 9,
        scene: "valley",
        // The same tower's shaft runs through the air from its top (view depth 1503 m)
        // towards the camera to the ground (about 410 m), across the split between the
        // second and the third cascade (914.6 m); the sun's azimuth turns 6 degrees either
        // way, so the shaft swings and the split slides along it.
        sweep: Sweep::SunAzimuth {
            from: -6.0,
            to: 6.0,
        },
    },
];

/// Whether `variant` draws an atmosphere's shafts by its own method: the outdoor passes are
/// epipolar (or their brute force); the frame draws them so for every other method too, so
/// another method's rows there would repeat the epipolar ones under that method's bounds.
pub fn draws_outdoor(variant: &Variant) -> bool {
    matches!(variant.method, Method::Epipolar | Method::BruteForce)
}

/// The cases `variant` runs, in report order: [`CASES`], then [`OUTDOOR_CASES`] where it
/// [`draws_outdoor`].
pub fn cases_for(variant: &Variant) -> impl Iterator<Item = &'static Case> {
    let outdoor: &'static [Case] = if draws_outdoor(variant) {
        OUTDOOR_CASES
    } else {
        &[]
    };
    CASES.iter().chain(outdoor)
}

/// Hours after noon, in the afternoon, when the sun of `path` stands at `elevation` radians:
/// from `sin e = sin(lat) sin(dec) + cos(lat) cos(dec) cos(h)` for the hour angle h; `None`
/// where the sun never reaches that elevation on the day.
pub fn afternoon_hours(path: &SunPath, elevation: f64) -> Option<f64> {
    let (sin_lat, cos_lat) = path.latitude.sin_cos();
    let (sin_dec, cos_dec) = path.declination.sin_cos();
    let cos_h = (elevation.sin() - sin_lat * sin_dec) / (cos_lat * cos_dec);
    (cos_h.abs() <= 1.0 && cos_h.is_finite()).then(|| 12.0 + cos_h.acos().to_degrees() / 15.0)
}

/// Moves the sun of `scene`'s atmosphere along its path to `elevation` radians in the
/// afternoon, the light with it.
pub(crate) fn set_sun_elevation(scene: &mut Scene, elevation: f64) -> Result<(), String> {
    let Some(atmosphere) = scene.atmosphere.as_mut() else {
        return Err("the scene's medium is not an atmosphere: its sun has no path".into());
    };
    let hours = afternoon_hours(&atmosphere.sun_path, elevation).ok_or_else(|| {
        format!(
            "the sun does not reach {:.2} degrees at this latitude and declination",
            elevation.to_degrees()
        )
    })?;
    atmosphere.set_time_of_day(&mut scene.light, hours);
    Ok(())
}

/// A sweep that turns the sun's direction itself leaves no time of day that places it there:
/// the atmosphere forgets the file's. The sky's sun follows the light either way (the `sun`
/// block is built from the light's direction).
pub(crate) fn sun_placed_by_direction(scene: &mut Scene) {
    if let Some(atmosphere) = scene.atmosphere.as_mut() {
        atmosphere.time_of_day = None;
    }
}

/// One flag a pixel of a `size` screen (row-major, as readbacks are): the pixel's centre
/// ray lies within the sun's disc, or within a pixel of it, on a scene whose medium is an
/// atmosphere; empty (no pixel) for any other scene. The sky pass draws the disc at
/// irradiance over its solid angle (1.7e5 for the valley's sun) into both frames alike, so
/// where it falls on a pixel it, not the inscattering, would be the error's scale, and where
/// it moves by a pixel it, not the shafts, would be the frames' change.
pub fn sun_disc_pixels(scene: &Scene, size: [u32; 2]) -> Vec<bool> {
    let Some(atmosphere) = &scene.atmosphere else {
        return Vec::new();
    };
    let towards = -scene.light.kind.axis();
    let pixel = scene.camera.fov_y / f64::from(size[1].max(1));
    let cos = (atmosphere.planet.sun_angular_radius + pixel).cos();
    (0..size[1])
        .flat_map(|y| (0..size[0]).map(move |x| [f64::from(x), f64::from(y)]))
        .map(|p| scene.camera.ray_direction(p, size).dot(towards) > cos)
        .collect()
}

#[cfg(test)]
#[path = "outdoor_cases_tests.rs"]
mod tests;
