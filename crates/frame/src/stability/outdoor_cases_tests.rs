//! Each outdoor sweep hits its geometry: the sun's elevation and its place on the path, the
//! sun over and behind the camera, and the cascades' splits (from the same `split_depths`
//! the host fits the cascades with, for the cascade count the suite's profile plans) across
//! the tower and its shaft.

use super::*;
use crate::stability::cases::{positions, MOTION};
use epigraph_graph::ParamSet;
use epigraph_scene::cascades::{split_depths, CascadeSettings};
use epigraph_scene::light::LightKind;
use epigraph_scene::primitive::Shape;
use glam::{DVec3, DVec4};
use std::path::{Path, PathBuf};

/// The suite's screen: 96 x 54.
const ASPECT: f64 = 96.0 / 54.0;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn case(name: &str) -> (Case, Scene) {
    let case = *OUTDOOR_CASES.iter().find(|c| c.name == name).expect(name);
    let path = root()
        .join("graphs/scenes")
        .join(format!("{}.ron", case.scene));
    (
        case,
        epigraph_scene::load(&path).unwrap_or_else(|e| panic!("{e}")),
    )
}

fn close(a: f64, b: f64, tolerance: f64) {
    assert!((a - b).abs() < tolerance, "{a} vs {b}");
}

/// Unit direction towards the sun.
fn towards_sun(s: &Scene) -> DVec3 {
    -s.light.kind.axis()
}

/// The view depths the host splits the cascades at, for the `lavapipe` profile the suite
/// runs (the frame's default count where the profile sets none, as the plan does).
fn splits(s: &Scene) -> Vec<f64> {
    let profile = ParamSet::profile(&root().join("graphs/profiles.ron"), "lavapipe")
        .unwrap_or_else(|e| panic!("{e}"));
    let default = CascadeSettings::default();
    let count = profile.get("cascades").map_or(default.count, |v| v as u32);
    split_depths(s.camera.near, s.camera.far, count, default.lambda)
}

fn view_depth(s: &Scene, p: DVec3) -> f64 {
    (p - s.camera.position).dot(s.camera.forward())
}

/// NDC x and y of a world point in front of the camera.
fn ndc(s: &Scene, p: DVec3) -> (f64, f64) {
    let clip = s.camera.view_projection(ASPECT) * p.extend(1.0);
    assert!(clip.w > 0.0, "{p} is behind the camera");
    (clip.x / clip.w, clip.y / clip.w)
}

fn on_screen(s: &Scene, p: DVec3) -> bool {
    let (x, y) = ndc(s, p);
    x.abs() < 1.0 && y.abs() < 1.0
}

/// NDC of a direction (a point at infinity), in front of the camera.
fn ndc_of_direction(s: &Scene, d: DVec3) -> (f64, f64) {
    let clip = s.camera.view_projection(ASPECT) * DVec4::new(d.x, d.y, d.z, 0.0);
    assert!(clip.w > 0.0, "{d} points behind the camera");
    (clip.x / clip.w, clip.y / clip.w)
}

/// The first primitive, the 180 m tower 1.5 km out: its centre and half size.
fn tower(s: &Scene) -> (DVec3, DVec3) {
    match s.primitives[0].shape {
        Shape::Box { center, half_size } => (center, half_size),
        ref other => panic!("the valley's first primitive is a box: {other:?}"),
    }
}

fn corners(center: DVec3, half: DVec3) -> impl Iterator<Item = DVec3> {
    (0..8).map(move |i| {
        let sign = |bit: u32| if i & (1 << bit) == 0 { -1.0 } else { 1.0 };
        center + half * DVec3::new(sign(0), sign(1), sign(2))
    })
}

/// Height of the highest terrain vertex within a quad and a bit (130 m) of (x, z): the
/// ground there lies below it.
fn ground_below(s: &Scene, p: DVec3) -> f64 {
    let set = &s.meshes;
    let height = set
        .instances
        .iter()
        .flat_map(|inst| {
            set.meshes[inst.mesh].positions.iter().map(move |v| {
                inst.world
                    .transform_point3(DVec3::from_array(v.map(f64::from)))
            })
        })
        .filter(|v| (v.x - p.x).hypot(v.z - p.z) < 130.0)
        .map(|v| v.y)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(height.is_finite(), "no terrain under {p}");
    height
}

#[test]
fn afternoon_hours_invert_the_sun_paths_elevation() {
    let (_, base) = case("outdoor_sun_through_the_horizon");
    let path = base.atmosphere.expect("an atmosphere").sun_path;
    for degrees in [9.262_59f64, 5.0, 0.0, -1.0] {
        let hours = afternoon_hours(&path, degrees.to_radians()).expect("reached");
        assert!(hours > 12.0, "{hours}");
        close(path.elevation(hours).to_degrees(), degrees, 1e-6);
    }
    // The valley's 17:45 sun stands 9.26 degrees up.
    close(
        afternoon_hours(&path, 9.262_59f64.to_radians()).unwrap(),
        17.75,
        1e-4,
    );
    // At latitude 40 and declination 10 the sun never climbs past 60 degrees.
    assert_eq!(afternoon_hours(&path, 61f64.to_radians()), None);
}

#[test]
fn the_sun_sinks_through_the_horizon_on_its_path_and_stays_on_screen() {
    let (c, base) = case("outdoor_sun_through_the_horizon");
    for (t, degrees) in [(0.0, 5.0), (0.5, 2.0), (1.0, -1.0)] {
        let s = c.scene_at(&base, t, ASPECT).unwrap();
        let a = s.atmosphere.expect("an atmosphere");
        let hours = a.time_of_day.expect("placed by the time of day");
        // The light is the path's sun at that time: the sky's sun (built from the light's
        // direction) agrees with it.
        close(
            towards_sun(&s).dot(a.sun_path.towards_sun(hours)),
            1.0,
            1e-12,
        );
        close(towards_sun(&s).y.asin().to_degrees(), degrees, 1e-9);
        let (x, y) = ndc_of_direction(&s, towards_sun(&s));
        assert!(x.abs() < 0.9 && y.abs() < 0.9, "the sun at ({x}, {y})");
        assert_eq!(s.camera, base.camera);
    }
    // Still a fraction of a degree per motion step.
    let a = c.scene_at(&base, 0.5, ASPECT).unwrap();
    let b = c.scene_at(&base, 0.5 + MOTION, ASPECT).unwrap();
    close(
        towards_sun(&a).angle_between(towards_sun(&b)).to_degrees(),
        0.13,
        0.03,
    );
}

#[test]
fn the_sun_passes_over_to_behind_the_camera_and_the_sky_forgets_the_time() {
    let (c, base) = case("outdoor_sun_behind_the_camera");
    let cam = base.camera;
    for (t, degrees) in [(0.0, 80.0), (1.0, 160.0)] {
        let s = c.scene_at(&base, t, ASPECT).unwrap();
        close(
            towards_sun(&s).angle_between(cam.forward()).to_degrees(),
            degrees,
            1e-9,
        );
        // The direction places the sun now, not the file's 17:45.
        assert_eq!(s.atmosphere.expect("an atmosphere").time_of_day, None);
        assert!(
            towards_sun(&s).y > 0.3,
            "above the horizon: {}",
            towards_sun(&s)
        );
    }
    // Behind the camera at the last position: the antisolar point, where the shafts
    // converge, is on screen below the middle.
    let end = c.scene_at(&base, positions(3)[2], ASPECT).unwrap();
    let (x, y) = ndc_of_direction(&end, -towards_sun(&end));
    assert!(
        x.abs() < 0.05 && y < -0.5 && y > -1.0,
        "antisolar point ({x}, {y})"
    );
}

#[test]
fn the_tower_crosses_the_first_split_from_the_second_cascade_to_the_first() {
    let (c, base) = case("outdoor_tower_across_the_first_split");
    let (center, half) = tower(&base);
    let split = splits(&base)[1];
    let depths = |t: f64| {
        let s = c.scene_at(&base, t, ASPECT).unwrap();
        let d: Vec<f64> = corners(center, half).map(|p| view_depth(&s, p)).collect();
        let range = (
            d.iter().copied().fold(f64::INFINITY, f64::min),
            d.iter().copied().fold(0.0, f64::max),
        );
        (s, range)
    };
    let [first, middle, last] = positions(3)[..] else {
        panic!("three positions")
    };
    let (_, (near, _)) = depths(first);
    assert!(
        near > split + 20.0,
        "wholly beyond the split at first: {near} vs {split}"
    );
    let (_, (near, far)) = depths(middle);
    assert!(
        near < split && far > split,
        "across it: {near}..{far} vs {split}"
    );
    let (s, (_, far)) = depths(last);
    assert!(
        far < split - 20.0,
        "wholly in front of it last: {far} vs {split}"
    );
    for t in [0.0, 1.0] {
        let (s, _) = depths(t);
        // The camera keeps its direction, flies above the ground, and sees the tower.
        close(s.camera.forward().dot(base.camera.forward()), 1.0, 1e-12);
        let ground = ground_below(&s, s.camera.position);
        assert!(
            s.camera.position.y > ground + 10.0,
            "{} over {ground}",
            s.camera.position
        );
        assert!(
            on_screen(&s, center),
            "the tower's centre at {:?}",
            ndc(&s, center)
        );
    }
    assert!(on_screen(&s, center + DVec3::Y * half.y));
}

#[test]
fn the_towers_shaft_spans_the_split_between_the_second_and_third_cascades() {
    let (c, base) = case("outdoor_shaft_across_a_split");
    let (center, half) = tower(&base);
    let top = center + DVec3::Y * half.y;
    let split = splits(&base)[2];
    let mut along = Vec::new();
    for t in [0.0, 0.5, 1.0] {
        let s = c.scene_at(&base, t, ASPECT).unwrap();
        assert_eq!(s.camera, base.camera);
        assert_eq!(s.atmosphere.expect("an atmosphere").time_of_day, None);
        let LightKind::Directional { direction, .. } = s.light.kind else {
            panic!("the sun")
        };
        // The shaft's axis: from the tower's top along the sunlight down to the ground
        // beneath it (at most the highest vertex within a quad of where it lands).
        let mut end = top;
        while end.y > ground_below(&s, end) {
            end += direction * 10.0;
        }
        let (d0, d1) = (view_depth(&s, top), view_depth(&s, end));
        assert!(
            d0 > split + 200.0 && d1 < split - 200.0,
            "t = {t}: the shaft from {d0} to {d1} m spans the split at {split} m"
        );
        // Where the split meets the shaft, in the air and on screen.
        let k = (d0 - split) / (d0 - d1);
        let at = top + (end - top) * k;
        assert!(at.y > ground_below(&s, at) + 30.0, "{at} in the air");
        assert!(on_screen(&s, at), "the crossing at {:?}", ndc(&s, at));
        along.push((at - top).length());
    }
    // The split slides along the shaft as the sun turns (tens of metres over the sweep).
    assert!((along[0] - along[2]).abs() > 15.0, "{along:?}");
    let turned = |t: f64| c.scene_at(&base, t, ASPECT).unwrap().light.kind.axis();
    close(
        turned(0.0).angle_between(turned(1.0)).to_degrees(),
        12.0 * base.light.kind.axis().y.acos().sin(),
        0.1,
    );
}

#[test]
fn the_sun_disc_flags_the_pixels_round_the_suns_direction_alone() {
    let (_, base) = case("outdoor_shaft_across_a_split");
    // 384 x 216 has the suite's aspect; a pixel is 0.28 degrees, the disc 0.27 across.
    let size = [384, 216];
    let flags = sun_disc_pixels(&base, size);
    assert_eq!(flags.len(), 384 * 216);
    let (x, y) = ndc_of_direction(&base, towards_sun(&base));
    let (px, py) = ((x + 1.0) * 192.0, (1.0 - y) * 108.0);
    assert!(
        flags[py as usize * 384 + px as usize],
        "the sun's pixel ({px}, {py})"
    );
    let n = flags.iter().filter(|f| **f).count();
    assert!((4..=20).contains(&n), "{n} pixels");
    // A scene without an atmosphere draws no disc.
    let path = root().join("graphs/scenes/sun_occluders.ron");
    let indoor = epigraph_scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    assert!(sun_disc_pixels(&indoor, size).is_empty());
}

#[test]
fn the_outdoor_cases_run_with_the_epipolar_variant_alone() {
    let count = |name: &str| cases_for(Variant::by_name(name).unwrap()).count();
    assert_eq!(count("epipolar"), CASES.len() + OUTDOOR_CASES.len());
    assert_eq!(count("brute_force"), CASES.len() + OUTDOOR_CASES.len());
    assert_eq!(count("froxel"), CASES.len());
    assert_eq!(count("march_half"), CASES.len());
    // Names are unique across both lists (the CSV and the PNGs are named by them).
    let names: Vec<&str> = cases_for(Variant::by_name("epipolar").unwrap())
        .map(|c| c.name)
        .collect();
    for (i, n) in names.iter().enumerate() {
        assert!(!names[..i].contains(n), "{n} twice");
    }
}
