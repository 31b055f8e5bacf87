//! Each sweep of [`super::CASES`] hits its geometry exactly, on the scenes it moves.

use super::*;
use std::path::Path;

const ASPECT: f64 = 16.0 / 9.0;

fn case(name: &str) -> (Case, Scene) {
    let case = *CASES.iter().find(|c| c.name == name).expect(name);
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../graphs/scenes")
        .join(format!("{}.ron", case.scene));
    (
        case,
        epigraph_scene::load(&path).unwrap_or_else(|e| panic!("{e}")),
    )
}

fn light(s: &Scene) -> DVec3 {
    s.light.kind.position().expect("positional light")
}

fn close(a: f64, b: f64) {
    assert!((a - b).abs() < 1e-9, "{a} vs {b}");
}

#[test]
fn positions_leave_room_for_the_motion() {
    assert_eq!(positions(3), vec![0.0, 0.49, 0.98]);
    assert_eq!(positions(1), vec![0.5]);
}

#[test]
fn light_crosses_the_right_border_at_the_middle() {
    let (c, base) = case("light_across_screen_border");
    for (t, x) in [(0.0, 0.9), (0.5, 1.0), (1.0, 1.1)] {
        let s = c.scene_at(&base, t, ASPECT).unwrap();
        let clip = s.camera.view_projection(ASPECT) * light(&s).extend(1.0);
        close(clip.x / clip.w, x);
        close(
            clip.y / clip.w,
            base.camera
                .view_projection(ASPECT)
                .project_point3(light(&s))
                .y,
        );
    }
}

#[test]
fn sun_and_point_light_pass_from_in_front_to_behind_the_camera() {
    // Clip w of the light: positive in front of the camera, zero on its w = 0 plane.
    let (c, base) = case("light_behind_camera");
    let w = |t: f64| {
        let s = c.scene_at(&base, t, ASPECT).unwrap();
        (s.camera.view_projection(ASPECT) * light(&s).extend(1.0)).w
    };
    close(w(0.0), 3.0);
    close(w(0.5), 0.0);
    close(w(1.0), -3.0);
    let (c, base) = case("sun_through_camera_w0_plane");
    let w = |t: f64| {
        let s = c.scene_at(&base, t, ASPECT).unwrap();
        let towards = -s.light.kind.axis();
        (s.camera.view_projection(ASPECT) * towards.extend(0.0)).w
    };
    close(w(0.5), 0.0);
    assert!(w(0.0) > 0.1 && w(1.0) < -0.1, "{} {}", w(0.0), w(1.0));
    // Over the camera: the sun stays above the horizon.
    assert!(c.scene_at(&base, 1.0, ASPECT).unwrap().light.kind.axis().y < -0.5);
}

#[test]
fn camera_crosses_the_spot_cone_and_its_apex_plane() {
    let (c, base) = case("camera_across_spot_cone");
    let LightKind::Spot {
        cone_half_angle, ..
    } = base.light.kind
    else {
        panic!("spot")
    };
    for (t, k) in [(0.0, 0.6), (0.5, 1.0), (1.0, 1.4)] {
        let s = c.scene_at(&base, t, ASPECT).unwrap();
        let to_camera = (s.camera.position - light(&s)).normalize();
        close(
            to_camera.dot(s.light.kind.axis()).acos(),
            k * cone_half_angle,
        );
        assert!(
            s.camera.position.y > 0.5,
            "above the ground: {}",
            s.camera.position
        );
    }
    let (c, base) = case("camera_through_light_plane");
    for (t, d) in [(0.0, 1.0), (0.5, 0.0), (1.0, -1.0)] {
        let s = c.scene_at(&base, t, ASPECT).unwrap();
        close((s.camera.position - light(&s)).dot(s.light.kind.axis()), d);
    }
}

#[test]
fn camera_approaches_the_light_looking_straight_at_it() {
    let (c, base) = case("looking_at_the_light");
    for (t, d) in [(0.0, 8.0), (1.0, 0.4)] {
        let s = c.scene_at(&base, t, ASPECT).unwrap();
        close((light(&s) - s.camera.position).length(), d);
        close(
            s.camera
                .forward()
                .dot((light(&s) - s.camera.position).normalize()),
            1.0,
        );
        // The shadow range still reaches the camera's far plane.
        close(s.light.far, d + s.camera.far);
    }
}

#[test]
fn light_on_the_axis_short_traces_and_roll() {
    let (c, base) = case("light_on_the_view_axis");
    let s = c.scene_at(&base, 0.3, ASPECT).unwrap();
    let to_light = (light(&s) - s.camera.position).normalize();
    close(to_light.dot(s.camera.forward()), -1.0);
    let (c, base) = case("short_traces");
    let s = c.scene_at(&base, 1.0, ASPECT).unwrap();
    close(s.camera.position.y, 0.12);
    close(s.camera.forward().y, -1.0);
    let (c, base) = case("camera_roll_across_the_seam");
    let (_, up0) = camera_basis(&base);
    let s = c.scene_at(&base, 1.0, ASPECT).unwrap();
    // Rolled a quarter turn: the new up is the old right (or its opposite), still
    // perpendicular to an unchanged view direction.
    close(s.camera.up.dot(up0), 0.0);
    close(s.camera.up.dot(s.camera.forward()), 0.0);
    assert_eq!(s.camera.position, base.camera.position);
    // The thin-occluder sweep starts at the scene's own camera.
    let (c, base) = case("thin_occluders");
    let s = c.scene_at(&base, 0.0, ASPECT).unwrap();
    assert!((s.camera.position - base.camera.position).length() < 1e-3);
    let end = c.scene_at(&base, 1.0, ASPECT).unwrap().camera.position;
    assert!(end.y > 0.2 && end.y < 0.4, "{end}");
}

#[test]
fn corpus_cases_turn_the_sun_and_shift_the_camera_and_light() {
    let (c, base) = case("corpus_room_window_sun_turn");
    let axis = |t: f64| c.scene_at(&base, t, ASPECT).unwrap().light.kind.axis();
    close(axis(0.5).dot(base.light.kind.axis()), 1.0);
    close(axis(0.0).y, base.light.kind.axis().y);
    let horizontal = |v: DVec3| DVec3::new(v.x, 0.0, v.z).normalize();
    close(
        horizontal(axis(0.0)).dot(horizontal(axis(1.0))),
        10f64.to_radians().cos(),
    );
    let (c, base) = case("corpus_inside_shaft_step_out");
    let s = c.scene_at(&base, 0.5, ASPECT).unwrap();
    close((s.camera.position - base.camera.position).x, 1.0);
    close(s.camera.forward().dot(base.camera.forward()), 1.0);
    let (c, base) = case("corpus_louvre_wall_lamp_shift");
    let s = c.scene_at(&base, 1.0, ASPECT).unwrap();
    close((light(&s) - light(&base)).x, 1.0);
    close(s.light.kind.axis().dot(base.light.kind.axis()), 1.0);
    // The bulb stays outside the right border over the whole sweep.
    let (c, base) = case("corpus_light_off_screen_border");
    for t in [0.0, 1.0] {
        let s = c.scene_at(&base, t, ASPECT).unwrap();
        let ndc = s.camera.view_projection(ASPECT).project_point3(light(&s));
        assert!(ndc.x > 1.0 && ndc.x < 1.25, "{ndc}");
    }
}

#[test]
fn medium_sweeps_scale_density_and_set_anisotropy() {
    let (c, base) = case("extreme_density");
    let ext = base.medium.extinction();
    for (t, k) in [(0.0, 1e-3), (1.0, 30.0)] {
        let e = c.scene_at(&base, t, ASPECT).unwrap().medium.extinction();
        assert!(
            (e - ext * k).length() < 1e-12 * k.max(1.0),
            "{e} vs {}",
            ext * k
        );
    }
    let (c, base) = case("extreme_anisotropy");
    close(
        c.scene_at(&base, 0.0, ASPECT).unwrap().medium.mie_phase.g(),
        -0.9,
    );
    close(
        c.scene_at(&base, 1.0, ASPECT).unwrap().medium.mie_phase.g(),
        0.95,
    );
    assert_eq!(c.scene_at(&base, 0.3, ASPECT).unwrap().camera, base.camera);
}
