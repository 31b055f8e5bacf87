//! Every shipped scene loads, and its derived figures are what the file says.

use epigraph_scene::light::LightKind;
use epigraph_scene::params::graph_params;
use epigraph_scene::uniforms::{light_uniform, primitives_gpu, surfaces_uniform};
use epigraph_scene::{load, Scene};
use glam::{DVec3, Vec4Swizzles};
use std::path::PathBuf;

fn scene(name: &str) -> Scene {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../graphs/scenes")
        .join(name);
    load(&path).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn every_scene_file_loads() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../graphs/scenes");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .expect("graphs/scenes exists")
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.ends_with(".ron"))
        .collect();
    names.sort();
    assert!(names.len() >= 10, "{names:?}");
    for n in &names {
        let s = scene(n);
        assert!(s.shadow_size >= 256, "{n}");
    }
}

#[test]
fn colonnade_is_a_shadowed_spot_light() {
    let s = scene("spot_colonnade.ron");
    let p = graph_params(&s);
    assert_eq!(p["point_light"], 1.0);
    assert_eq!(p["spot_light"], 1.0);
    assert_eq!(p["colored_shafts"], 0.0);
    assert_eq!(p["shadow.size"], 1024.0);
    assert_eq!(p["table_range"], 120.0);
    assert_eq!(s.primitives.len(), 9);
    // The cone's axis lands on the centre of the shadow map.
    let LightKind::Spot { target, .. } = s.light.kind else {
        panic!("spot")
    };
    let uv = s.light.shadow_coords(target).expect("in front");
    assert!(
        (uv.x - 0.5).abs() < 1e-12 && (uv.y - 0.5).abs() < 1e-12,
        "{uv}"
    );
    let u = light_uniform(&s);
    assert!((u.direction.w - 35f32.to_radians().cos()).abs() < 1e-6);
    assert_eq!(u.kind.x, 1);
    assert_eq!(u.radiance.w, 1024.0);
}

#[test]
fn sun_scene_is_directional_with_orthographic_shadows() {
    let s = scene("sun_occluders.ron");
    let p = graph_params(&s);
    assert_eq!((p["point_light"], p["directional_light"]), (0.0, 1.0));
    let axis = s.light.kind.axis();
    assert!((axis - DVec3::new(0.25, -1.0, -0.35).normalize()).length() < 1e-12);
    // Orthographic: moving along the light direction changes depth, not the texel.
    let a = s.light.shadow_coords(DVec3::new(1.0, 2.0, 3.0)).unwrap();
    let b = s
        .light
        .shadow_coords(DVec3::new(1.0, 2.0, 3.0) + axis * 5.0)
        .unwrap();
    assert!((a.truncate() - b.truncate()).length() < 1e-12);
    assert!((b.z - a.z - 5.0 / 48.0).abs() < 1e-12, "{} {}", a.z, b.z);
    assert!((s.medium.extinction() - DVec3::new(0.0278, 0.0355, 0.0551)).length() < 1e-12);
}

#[test]
fn point_room_has_windows_in_its_front_wall() {
    let s = scene("point_room.ron");
    let light = s.light.kind.position().expect("positional");
    let cast = |to: DVec3| {
        let d = (to - light).normalize();
        epigraph_scene::primitive::cast(&s.primitives, light, d, 1e-6).map(|(i, h)| (i, h.t))
    };
    // Through the middle window the light reaches the ground outside; next to it, a pier.
    let (i, t) = cast(DVec3::new(0.0, 2.0, 4.0)).expect("hits the ground far outside");
    assert_eq!(i, 0, "ground plane");
    assert!(t > 6.0, "{t}");
    let (i, t) = cast(DVec3::new(1.25, 2.0, 4.0)).expect("pier");
    assert_eq!(i, 5);
    // The pier's inner face is at z = 3.9, 7.4 of the 7.5 m the ray travels along z.
    let expected = DVec3::new(1.25, -0.5, 7.5).length() * 7.4 / 7.5;
    assert!((t - expected).abs() < 1e-9, "{t} vs {expected}");
}

#[test]
fn stained_glass_fills_the_colour_block() {
    let s = scene("stained_glass.ron");
    assert_eq!(graph_params(&s)["colored_shafts"], 1.0);
    let u = surfaces_uniform(&s);
    assert_eq!(
        (u.counts.x, u.counts.y, u.counts.z, u.counts.w),
        (5, 1, 3, 3)
    );
    assert_eq!(u.ambient.y, 4.0);
    assert_eq!(u.glass_colors[2].xyz(), glam::Vec3::new(0.25, 0.35, 1.0));
    assert_eq!(u.glass_colors[4], glam::Vec4::ZERO);
    let g = s.glass.as_ref().expect("glass");
    // Light through the lower-left tile (row 0, column 0) takes colour 0; the centre tile colour 4 % 4 = 0.
    let light = s.light.kind.position().unwrap();
    let through = |p: DVec3| g.transmittance(light, light + (p - light) * 2.0);
    assert_eq!(
        through(g.center + g.tangent * -1.2 + g.bitangent * -1.2),
        DVec3::new(1.0, 0.2, 0.2)
    );
    assert_eq!(
        through(g.center + g.tangent * 1.2 + g.bitangent * -1.2),
        DVec3::new(0.25, 0.35, 1.0)
    );
    assert_eq!(through(g.center + g.tangent * 3.0), DVec3::ONE);
}

#[test]
fn open_scenes_have_nothing_to_cast_shadows() {
    let s = scene("unshadowed_point.ron");
    assert!(s.primitives.is_empty());
    assert_eq!(primitives_gpu(&s).len(), 1, "a zeroed stand-in element");
    assert_eq!(surfaces_uniform(&s).counts.x, 0);
    assert_eq!(s.light.radiance, DVec3::splat(100.0));
}

#[test]
fn three_lights_has_a_sun_a_lamp_and_a_spot_in_one_room() {
    let s = scene("three_lights.ron");
    let codes: Vec<u32> = s.lights().map(|l| l.kind.code()).collect();
    assert_eq!(codes, [2, 0, 1]);
    assert!(s.lights().all(|l| l.casts_shadows));
    assert_eq!(epigraph_scene::reach::rendered_lights(&s), [0, 1, 2]);
    let p = graph_params(&s);
    assert_eq!(p["lights"], 3.0);
    assert_eq!(
        (p["lights.point"], p["lights.spot"], p["lights.shadowed"]),
        (6.0, 4.0, 7.0)
    );
    assert_eq!((p["directional_light"], p["point_light"]), (1.0, 0.0));
    let cast = |from: DVec3, to: DVec3| {
        epigraph_scene::primitive::cast(&s.primitives, from, (to - from).normalize(), 1e-6)
            .map(|(i, _)| i)
    };
    // The sun reaches the floor through the window's south pane, and the wall beside it.
    let sun = s.light.kind.axis();
    let pane = DVec3::new(6.1, 2.0, 0.75);
    assert_eq!(
        cast(pane - sun * 20.0, pane + sun),
        Some(0),
        "the floor inside"
    );
    let pier = DVec3::new(6.1, 2.0, 2.5);
    assert_eq!(
        cast(pier - sun * 20.0, pier + sun),
        Some(8),
        "the south pier"
    );
    // The spot's axis lands on the floor, past the column its cone holds.
    let spot = s.more_lights[1].kind.position().expect("positional");
    assert_eq!(cast(spot, DVec3::new(-3.8, 0.0, 0.8)), Some(0));
    assert_eq!(
        cast(spot, DVec3::new(-2.7, 2.0, 1.8)),
        Some(13),
        "the column"
    );
}
