//! The page's time-of-day slider, for a scene whose medium is an atmosphere: the hours it
//! shows and how the page's scene follows the sun the frame moved. Pure, so that its rules
//! are tested natively.

use epigraph_scene::Scene;

/// Where the slider stands when the scene file leaves the time of day out (its light's
/// direction stands until the slider moves).
pub const NOON: f64 = 12.0;

/// The hours the slider shows (0 to 24): the time the sun was placed at, else [`NOON`];
/// `None` for a scene without an atmosphere, which shows no slider.
pub fn time_of_day(scene: &Scene) -> Option<f64> {
    scene
        .atmosphere
        .as_ref()
        .map(|a| a.time_of_day.unwrap_or(NOON))
}

/// Takes the sun and the time of day from `shown`, the scene the frame shows after its time
/// of day was set, into `moved`, the scene the page moves and compiles: a later move or
/// compile keeps the sun where it went.
pub fn follow_sun(moved: &mut Scene, shown: &Scene) {
    moved.light = shown.light;
    moved.atmosphere = shown.atmosphere;
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    /// A scene on Earth at latitude 40 and declination 10, `time` its atmosphere's
    /// `time_of_day` field (or none).
    fn outdoor(time: &str) -> Scene {
        let text = format!(
            "(
    camera: (position: (0.0, 2.0, 0.0), target: (-100.0, 10.0, 0.0), fov_y_degrees: 60.0, near: 1.0, far: 30000.0),
    light: Directional(direction: (1.0, -0.2, 0.0), irradiance: 12.0, color: (1.0, 1.0, 1.0),
        shadow_center: (0.0, 0.0, 0.0), shadow_extent: 300.0),
    atmosphere: (planet: Earth, {time} latitude: 40.0, declination: 10.0),
    shadow: (size: 256),
    primitives: [Plane(normal: (0.0, 1.0, 0.0), offset: 0.0, albedo: (0.3, 0.3, 0.3))],
)"
        );
        epigraph_scene::parse(Path::new("outdoor.ron"), &text).unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn only_a_scene_with_an_atmosphere_has_a_time_of_day() {
        assert_eq!(time_of_day(&outdoor("time_of_day: 17.5,")), Some(17.5));
        assert_eq!(time_of_day(&outdoor("")), Some(NOON));
        let mut clear = outdoor("");
        clear.atmosphere = None;
        assert_eq!(time_of_day(&clear), None);
    }

    #[test]
    fn the_page_follows_the_sun_the_frame_moved() {
        let mut moved = outdoor("time_of_day: 17.5,");
        moved.camera.position.x += 5.0;
        let mut shown = outdoor("time_of_day: 17.5,");
        let mut a = shown.atmosphere.unwrap();
        a.set_time_of_day(&mut shown.light, 12.0);
        shown.atmosphere = Some(a);
        follow_sun(&mut moved, &shown);
        assert_eq!(time_of_day(&moved), Some(12.0));
        // The noon sun stands 90 - 40 + 10 degrees up, due south (+z): it travels down and north.
        let travels = moved.light.kind.axis();
        let expected = [0.0, -60f64.to_radians().sin(), -60f64.to_radians().cos()];
        for (got, want) in travels.to_array().into_iter().zip(expected) {
            assert!((got - want).abs() < 1e-12, "{travels} against {expected:?}");
        }
        assert_eq!(moved.camera.position.x, 5.0, "the page's camera stays");
    }
}
