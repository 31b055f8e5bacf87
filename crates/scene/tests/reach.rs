//! Which lights reach the camera's view (`reach::reaches_view`), the lights a frame renders
//! (`reach::rendered_lights`) and the graph parameters over them: the count, the bit masks
//! and the single-light keys describing the first rendered light.

mod support;

use epigraph_scene::params::graph_params;
use epigraph_scene::reach::{reaches_view, rendered_lights};
use epigraph_scene::Scene;
use support::{scene, with_lights, SPOT, SUN};

// GOOD's camera stands at (0, 1, 8) looking down -Z (towards (0, 2, 0)) and traces 30 m.

/// A spot behind the camera, pointing away from what it sees.
const SPOT_BEHIND: &str = "Spot(position: (0.0, 2.0, 12.0), target: (0.0, 2.0, 20.0), cone_half_angle_degrees: 30.0, intensity: 10.0)";

/// A narrow spot high above the view, shining level over it.
const SPOT_ABOVE: &str = "Spot(position: (0.0, 40.0, 0.0), target: (0.0, 40.0, -10.0), cone_half_angle_degrees: 10.0, intensity: 10.0)";

/// A point light behind the camera.
const LAMP_BEHIND: &str =
    "Point(position: (0.0, 2.0, 12.0), target: (0.0, 2.0, 20.0), intensity: 5.0)";

/// Whether each light of `s` reaches its view.
fn reach(s: &Scene) -> Vec<bool> {
    s.lights().map(|l| reaches_view(s, l)).collect()
}

#[test]
fn a_spot_behind_the_camera_pointing_away_does_not_reach() {
    let s = scene(&with_lights(&[SPOT, SPOT_BEHIND, SPOT_ABOVE]));
    assert_eq!(reach(&s), [true, false, false]);
    assert_eq!(rendered_lights(&s), [0]);
}

#[test]
fn a_spot_pointing_into_the_view_reaches() {
    let s = scene(&with_lights(&[SPOT]));
    assert!(reaches_view(&s, &s.light));
    // The same spot behind the camera turned round towards it.
    let towards = SPOT_BEHIND.replace("(0.0, 2.0, 20.0)", "(0.0, 2.0, 0.0)");
    let s = scene(&with_lights(&[&towards]));
    assert!(reaches_view(&s, &s.light));
}

#[test]
fn point_and_directional_lights_always_reach_unless_dark() {
    let s = scene(&with_lights(&[LAMP_BEHIND, SUN]));
    assert_eq!(reach(&s), [true, true]);
    let dark = LAMP_BEHIND.replace("intensity: 5.0", "intensity: 0.0");
    let dark_spot = SPOT.replace("intensity: 10.0", "intensity: 0.0");
    let s = scene(&with_lights(&[&dark, &dark_spot, SUN]));
    assert_eq!(reach(&s), [false, false, true]);
    assert_eq!(rendered_lights(&s), [2]);
}

#[test]
fn a_frame_renders_the_first_light_when_none_reaches() {
    let s = scene(&with_lights(&[SPOT_BEHIND, SPOT_ABOVE]));
    assert_eq!(reach(&s), [false, false]);
    assert_eq!(rendered_lights(&s), [0]);
    let p = graph_params(&s);
    assert_eq!(
        (p["lights"], p["lights.spot"], p["spot_light"]),
        (1.0, 1.0, 1.0)
    );
}

#[test]
fn masks_of_a_three_light_scene() {
    let lamp_unshadowed =
        LAMP_BEHIND.replace("intensity: 5.0", "intensity: 5.0, casts_shadows: false");
    let s = scene(&with_lights(&[SPOT, SUN, &lamp_unshadowed]));
    assert_eq!(rendered_lights(&s), [0, 1, 2]);
    let p = graph_params(&s);
    assert_eq!(p["lights"], 3.0);
    // Bits 0 (the spot) and 2 (the lamp) use the point-light table; only bit 0 is a spot.
    assert_eq!(p["lights.point"], 5.0);
    assert_eq!(p["lights.spot"], 1.0);
    // The lamp casts no shadows.
    assert_eq!(p["lights.shadowed"], 3.0);
    // The single-light keys are the spot's.
    let first = [p["point_light"], p["spot_light"], p["directional_light"]];
    assert_eq!(first, [1.0, 1.0, 0.0]);
    assert_eq!(p["shadow_casters"], 1.0);
}

#[test]
fn masks_and_keys_skip_a_light_that_does_not_reach() {
    let s = scene(&with_lights(&[SPOT_BEHIND, SUN, LAMP_BEHIND, SPOT]));
    assert_eq!(rendered_lights(&s), [1, 2, 3]);
    let p = graph_params(&s);
    assert_eq!(p["lights"], 3.0);
    // Rendered: the sun (bit 0), the lamp (bit 1), the spot (bit 2).
    assert_eq!((p["lights.point"], p["lights.spot"]), (6.0, 4.0));
    assert_eq!(p["lights.shadowed"], 7.0);
    // Instance 0 is the sun, not the unrendered first light.
    let first = [p["point_light"], p["spot_light"], p["directional_light"]];
    assert_eq!(first, [0.0, 0.0, 1.0]);
    assert_eq!(s.light_at(rendered_lights(&s)[0]), &s.more_lights[0]);
}
