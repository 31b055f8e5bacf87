//! Scenes of several lights (`lights: [...]`): every light in file order, each checked and
//! given its own shadow planes, errors naming the light, at most `MAX_LIGHTS`, and the
//! scene-wide figures (table range, scaling, uniforms) covering every light.

mod support;

use epigraph_scene::light::LightKind;
use epigraph_scene::limits::MAX_LIGHTS;
use epigraph_scene::uniforms::{light_uniform, light_uniform_of};
use epigraph_scene::{load, parse};
use glam::DVec3;
use std::path::{Path, PathBuf};
use support::{only_error, position_of, scene, with_lights, GOOD, SPOT, SUN};

/// A point light at (3, 4, 2) looking at the origin.
const LAMP: &str =
    "Point(position: (3.0, 4.0, 2.0), target: (0.0, 0.0, 0.0), intensity: 5.0, casts_shadows: false)";

#[test]
fn a_lights_list_gives_every_light_in_file_order() {
    let s = scene(&with_lights(&[SPOT, SUN, LAMP]));
    assert_eq!(s.light_count(), 3);
    assert_eq!(s.more_lights.len(), 2);
    let codes: Vec<u32> = s.lights().map(|l| l.kind.code()).collect();
    assert_eq!(codes, [1, 2, 0]);
    assert_eq!(s.light_at(0), &s.light);
    assert_eq!(s.light_at(2), &s.more_lights[1]);
    assert_eq!(
        s.light_at(2).kind.position(),
        Some(DVec3::new(3.0, 4.0, 2.0))
    );
    let shadows: Vec<bool> = s.lights().map(|l| l.casts_shadows).collect();
    assert_eq!(shadows, [true, true, false]);
    // The first light is the one `light:` gives: the same scene as GOOD's.
    assert_eq!(s.light, scene(GOOD).light);
}

#[test]
fn every_light_gets_its_own_shadow_planes() {
    let s = scene(&with_lights(&[SPOT, SUN, LAMP]));
    let camera = s.camera.position;
    for l in s.lights() {
        match l.kind {
            LightKind::Directional { shadow_extent, .. } => {
                assert_eq!((l.near, l.far), (0.0, 2.0 * shadow_extent));
            }
            _ => {
                let p = l.kind.position().expect("positional");
                assert!((l.far - ((p - camera).length() + s.camera.far)).abs() < 1e-12);
                assert!(l.near > 0.0 && l.near < l.far, "{} {}", l.near, l.far);
            }
        }
    }
    assert_ne!(s.light.far, s.more_lights[1].far);
}

#[test]
fn light_and_lights_together_is_an_error_at_lights() {
    let src = GOOD.replace("    medium:", &format!("    lights: [{SUN}],\n    medium:"));
    let (line, column, text) = only_error(&src);
    assert_eq!(
        (line, column),
        (position_of(&src, "lights: [").0, 13),
        "{text}"
    );
    assert!(
        text.contains("lights: give either `light` or `lights`, not both"),
        "{text}"
    );
}

#[test]
fn an_empty_list_and_no_light_is_the_no_light_error() {
    let src = with_lights(&[]);
    let (_, _, text) = only_error(&src);
    assert!(text.contains("light: the scene has no light"), "{text}");
}

#[test]
fn a_seventeenth_light_is_an_error_at_that_light() {
    let lamp = "Point(position: (0.0, 5.0, 0.0), target: (0.0, 0.0, 0.0), intensity: 1.0)";
    let src = with_lights(&[lamp; MAX_LIGHTS + 1]);
    let (line, column, text) = only_error(&src);
    // GOOD's `light` starts on line 9, the list's first light on line 10: the 17th on 26.
    assert_eq!((line, column), (26, 9), "{text}");
    assert!(
        text.starts_with(
            "bad.ron:26:9: lights[16]: 17 lights given, more than the 16 a scene may have"
        ),
        "{text}"
    );
    let sixteen = scene(&with_lights(&[lamp; MAX_LIGHTS]));
    assert_eq!(sixteen.light_count(), MAX_LIGHTS);
}

#[test]
fn each_lights_errors_name_it() {
    let bad = LAMP.replace("intensity: 5.0", "intensity: -1.0");
    let src = with_lights(&[SPOT, SUN, &bad]);
    let (line, column, text) = only_error(&src);
    let (lamp_line, _) = position_of(&src, "intensity: -1.0");
    let lamp_column = src
        .lines()
        .nth(lamp_line as usize - 1)
        .expect("line")
        .find("-1.0");
    assert_eq!(
        (line, column as usize),
        (lamp_line, lamp_column.expect("value") + 1)
    );
    assert!(
        text.contains("lights[2].intensity: expected a finite number >= 0, found -1"),
        "{text}"
    );
    // Derived figures too: a lamp a tenth of a millimetre above the sphere has no f32 depth.
    let near = LAMP.replace("(3.0, 4.0, 2.0)", "(0.0, 2.0001, 0.0)");
    let (_, _, text) = only_error(&with_lights(&[SPOT, &near]));
    assert!(text.contains("lights[1].position: the light is"), "{text}");
    let bright = LAMP.replace("intensity: 5.0", "intensity: 1e30");
    let (_, _, text) = only_error(&with_lights(&[SUN, SPOT, &bright]));
    assert!(
        text.contains("lights[2].intensity: 1e30 is outside the range the GPU can hold"),
        "{text}"
    );
}

#[test]
fn the_table_range_covers_the_farthest_light() {
    let far_lamp = LAMP.replace("(3.0, 4.0, 2.0)", "(0.0, 1.0, -42.0)");
    let s = scene(&with_lights(&[SPOT, &far_lamp]));
    // The camera at (0, 1, 8) traces 30 m; the lamp 50 m away: D = 30 + 50.
    assert_eq!(s.camera.far, 30.0);
    assert!(
        (s.table_range() - 80.0).abs() < 1e-12,
        "{}",
        s.table_range()
    );
    assert_eq!(scene(GOOD).table_range(), 60.0);
}

#[test]
fn scaling_scales_every_light() {
    let s = scene(&with_lights(&[SPOT, SUN, LAMP]));
    let big = s.scaled(10.0).expect("a positive scale");
    for (a, b) in s.lights().zip(big.lights()) {
        assert!((b.far - a.far * 10.0).abs() < 1e-9, "{} {}", a.far, b.far);
        if let Some(p) = a.kind.position() {
            assert_eq!(b.kind.position(), Some(p * 10.0));
            assert_eq!(b.radiance, a.radiance * 100.0);
        } else {
            assert_eq!(b.radiance, a.radiance);
        }
    }
}

#[test]
fn only_the_first_light_carries_the_glass_flag() {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../graphs/scenes/stained_glass.ron");
    let mut s = load(&path).unwrap_or_else(|e| panic!("{e}"));
    s.more_lights.push(s.light);
    let (first, second) = (
        light_uniform(&s),
        light_uniform_of(&s, &s.more_lights[0], false),
    );
    assert_eq!((first.kind.y, second.kind.y), (1, 0));
    assert_eq!(first.view_proj, second.view_proj);
    assert_eq!(first, light_uniform_of(&s, &s.light, true));
}

#[test]
fn a_scene_of_one_light_has_none_more() {
    let s = parse(Path::new("good.ron"), GOOD).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.light_count(), 1);
    assert!(s.more_lights.is_empty());
    assert_eq!(s.lights().count(), 1);
    assert!(GOOD.contains(SPOT));
}
