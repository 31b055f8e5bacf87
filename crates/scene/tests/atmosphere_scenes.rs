//! Scenes whose medium is a planet's atmosphere: the fields default to the planet's, the
//! time of day places the sun, and every mistake is an error at its position.

use epigraph_atmosphere::{Atmosphere, Profile};
use epigraph_scene::light::LightKind;
use epigraph_scene::parse;
use glam::DVec3;
use std::path::Path;

/// A sunlit field; line 9 is the atmosphere's first field, `with` adds one on line 10.
const OUTDOOR: &str = "(
    camera: (position: (0.0, 2.0, 0.0), target: (-100.0, 10.0, 0.0), fov_y_degrees: 60.0,
             near: 1.0, far: 20000.0),
    light: Directional(direction: (1.0, -0.2, 0.0), irradiance: 10.0, color: (1.0, 0.9, 0.8),
                       shadow_center: (0.0, 0.0, 0.0), shadow_extent: 500.0),
    shadow: (size: 256),
    primitives: [Plane(normal: (0.0, 1.0, 0.0), offset: 0.0, albedo: (0.3, 0.3, 0.3))],
    atmosphere: (
        planet: Earth,
        time_of_day: 17.0,
    ),
)
";

fn only_error(src: &str) -> (u32, u32, String) {
    let errors = parse(Path::new("sky.ron"), src)
        .expect_err("the scene must be rejected")
        .0;
    assert_eq!(errors.len(), 1, "{errors:?}");
    let e = &errors[0];
    (e.location.line, e.location.column, e.to_string())
}

fn with(field: &str) -> String {
    OUTDOOR.replace(
        "        planet: Earth,\n",
        &format!("        planet: Earth,\n        {field},\n"),
    )
}

#[test]
fn an_atmosphere_takes_the_planets_values_and_clear_air_as_the_medium() {
    let scene = parse(Path::new("sky.ron"), OUTDOOR).unwrap_or_else(|e| panic!("{e}"));
    let a = scene.atmosphere.expect("an atmosphere");
    let mut earth = Atmosphere::earth();
    // The sun's irradiance is the light's.
    earth.sun_irradiance = DVec3::new(10.0, 9.0, 8.0);
    assert_eq!(a.planet, earth);
    assert_eq!(scene.medium.extinction(), DVec3::ZERO);
    assert_eq!(a.time_of_day, Some(17.0));
    // The light points away from where the path puts the sun at five in the afternoon.
    let LightKind::Directional { direction, .. } = scene.light.kind else {
        panic!("a directional sun")
    };
    let towards = a.sun_path.towards_sun(17.0);
    assert!(
        (direction + towards).length() < 1e-12,
        "{direction} {towards}"
    );
    assert!(
        towards.x < 0.0 && towards.y > 0.0,
        "in the west, above the horizon"
    );
}

#[test]
fn fields_override_the_planet() {
    let src =
        with("mie_g: 0.7, ozone_tent: (12000.0, 26000.0, 41000.0), ground_albedo: (0.1, 0.2, 0.3)");
    let a = parse(Path::new("sky.ron"), &src)
        .unwrap_or_else(|e| panic!("{e}"))
        .atmosphere
        .unwrap();
    assert_eq!(a.planet.mie_g, 0.7);
    assert_eq!(
        a.planet.ozone_profile,
        Profile::Tent {
            bottom: 12000.0,
            peak: 26000.0,
            top: 41000.0
        }
    );
    assert_eq!(a.planet.ground_albedo, DVec3::new(0.1, 0.2, 0.3));
    let synthetic = OUTDOOR.replace("planet: Earth", "planet: Synthetic");
    let s = parse(Path::new("sky.ron"), &synthetic).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.atmosphere.unwrap().planet.ground_radius, 1_000_000.0);
}

#[test]
fn a_medium_and_an_atmosphere_together_are_an_error_at_the_atmosphere() {
    let src = OUTDOOR.replace("    shadow:", "    medium: (mie: 0.01),\n    shadow:");
    let (line, column, text) = only_error(&src);
    assert_eq!((line, column), (9, 17), "{text}");
    assert!(text.contains("not both"), "{text}");
}

#[test]
fn a_scene_without_medium_or_atmosphere_is_an_error() {
    let start = OUTDOOR.find("    atmosphere:").unwrap();
    let end = OUTDOOR.find("    ),\n)").unwrap() + "    ),\n".len();
    let src = format!("{}{}", &OUTDOOR[..start], &OUTDOOR[end..]);
    let (_, _, text) = only_error(&src);
    assert!(text.contains("no medium"), "{text}");
}

#[test]
fn bad_values_point_at_their_field() {
    let (line, column, text) = only_error(&with("mie_extinction: 1e-6"));
    assert_eq!((line, column), (10, 25), "{text}");
    assert!(text.contains("less than its scattering"), "{text}");
    let (line, column, text) = only_error(&with("top_radius: 6000000.0"));
    assert_eq!((line, column), (10, 21), "{text}");
    assert!(text.contains("above the ground"), "{text}");
    let (line, _, text) = only_error(&OUTDOOR.replace("17.0", "25.0"));
    assert_eq!(line, 10, "{text}");
    assert!(
        text.contains("atmosphere.time_of_day") && text.contains("[0, 24]"),
        "{text}"
    );
    let (line, column, text) = only_error(&with("ozone_tent: (30000.0, 20000.0, 40000.0)"));
    assert_eq!((line, column), (10, 21), "{text}");
    assert!(text.contains("must rise"), "{text}");
    let (_, _, text) = only_error(&with("latitude: 91.0"));
    assert!(
        text.contains("atmosphere.latitude") && text.contains("[-90, 90]"),
        "{text}"
    );
}

#[test]
fn the_sun_of_an_atmosphere_is_one_directional_light() {
    let src = OUTDOOR.replace(
        "light: Directional(direction: (1.0, -0.2, 0.0)",
        "light: Point(position: (0.0, 5.0, 0.0), target: (1.0, 5.0, 0.0), intensity: 10.0, \
         color: (1.0, 1.0, 1.0)),\n    old_light: Directional(direction: (1.0, -0.2, 0.0)",
    );
    // An unknown field is refused before the light is looked at: drop it.
    let start = src.find("    old_light").unwrap();
    let end = src.find("shadow_extent: 500.0),\n").unwrap() + "shadow_extent: 500.0),\n".len();
    let src = format!("{}{}", &src[..start], &src[end..]);
    let (line, _, text) = only_error(&src);
    assert_eq!(line, 4, "{text}");
    assert!(text.contains("`Directional` light"), "{text}");
}
