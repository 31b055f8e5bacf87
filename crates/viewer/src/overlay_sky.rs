//! The overlay's sky, for a scene whose medium is an atmosphere: a time-of-day slider
//! (hours after midnight, 0 to 24 in tenths) that moves the sun along its day's path, as a
//! script's `TimeOfDay` does, and the sun's elevation it gave.

use crate::live_frame::LiveFrame;
use crate::overlay::Request;
use crate::script::HOURS;
use egui::Ui;
use epigraph_scene::atmosphere::SceneAtmosphere;
use epigraph_scene::light::Light;

/// Where the slider stands when the scene file leaves the time of day out (its light's
/// direction stands until the slider moves).
pub const NOON: f64 = 12.0;

/// The slider and the sun's elevation; nothing for a scene without an atmosphere. Every
/// change asks for the new time: only uniform blocks are written, nothing compiles.
pub(crate) fn time_of_day(ui: &mut Ui, live: &LiveFrame, requests: &mut Vec<Request>) {
    let shown = live.driver.scene();
    let Some(atmosphere) = &shown.atmosphere else {
        return;
    };
    let mut hours = slider_hours(atmosphere);
    let slider = egui::Slider::new(&mut hours, HOURS)
        .step_by(0.1)
        .fixed_decimals(1)
        .suffix(" h")
        .text("time of day");
    if ui.add(slider).changed() {
        requests.push(Request::TimeOfDay(hours));
    }
    ui.label(sun_elevation(&shown.light));
}

/// The hours the slider shows: the time the sun was placed at, else [`NOON`].
pub fn slider_hours(atmosphere: &SceneAtmosphere) -> f64 {
    atmosphere.time_of_day.unwrap_or(NOON)
}

/// `sun 50.0° above the horizon` (or below it) for the sun `light`, which travels along
/// its axis.
pub fn sun_elevation(light: &Light) -> String {
    let up = (-light.kind.axis().y).clamp(-1.0, 1.0);
    let degrees = up.asin().to_degrees();
    let side = if degrees < 0.0 { "below" } else { "above" };
    format!("sun {:.1}° {side} the horizon", degrees.abs())
}

#[cfg(test)]
mod tests {
    use super::*;
    use epigraph_scene::atmosphere::SunPath;
    use epigraph_scene::light::LightKind;
    use glam::DVec3;

    fn sun() -> Light {
        Light {
            kind: LightKind::Directional {
                direction: DVec3::NEG_Y,
                shadow_center: DVec3::ZERO,
                shadow_extent: 10.0,
            },
            radiance: DVec3::ONE,
            near: 0.1,
            far: 100.0,
            casts_shadows: true,
        }
    }

    fn atmosphere(time_of_day: Option<f64>) -> SceneAtmosphere {
        SceneAtmosphere {
            planet: epigraph_atmosphere::Atmosphere::earth(),
            sun_path: SunPath {
                latitude: 40f64.to_radians(),
                declination: 10f64.to_radians(),
            },
            time_of_day,
            origin_height: 0.0,
        }
    }

    #[test]
    fn the_slider_shows_the_time_the_sun_was_placed_at_else_noon() {
        assert_eq!(slider_hours(&atmosphere(Some(17.5))), 17.5);
        assert_eq!(slider_hours(&atmosphere(None)), NOON);
        let mut a = atmosphere(None);
        let mut light = sun();
        a.set_time_of_day(&mut light, 19.5);
        assert_eq!(slider_hours(&a), 19.5);
    }

    #[test]
    fn the_elevation_is_the_suns_above_or_below_the_horizon() {
        // At latitude 40 and declination 10 the noon sun stands 90 - 40 + 10 degrees up.
        let mut a = atmosphere(None);
        let mut light = sun();
        a.set_time_of_day(&mut light, 12.0);
        assert_eq!(sun_elevation(&light), "sun 60.0° above the horizon");
        a.set_time_of_day(&mut light, 0.0);
        // At midnight it is as far below the northern horizon: 90 - 40 - 10.
        assert_eq!(sun_elevation(&light), "sun 40.0° below the horizon");
    }
}
