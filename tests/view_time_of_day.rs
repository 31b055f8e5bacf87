//! The time of day of a scene whose medium is an atmosphere, set by script steps as the
//! overlay's slider sets it: the sun goes where its day's path puts it at those hours (and
//! stays there through a camera move), the frame is `render`'s of the scene file at that
//! time, and the noon sky is brighter and bluer than the sky at sunset.

#[allow(dead_code)] // `view` is at the shared size; this test renders smaller
mod view_support;

use epigraph_scene::atmosphere::SunPath;
use view_support::{assert_success, copied_root, on_copy, psnr, render_at, rgb, script, stderr};

const SCENE: &str = "graphs/scenes/outdoor.ron";
/// Tiny: the sky is a few thousand pixels, and lavapipe renders it in seconds.
const SIZE: &str = "48x27";
const NOON: f64 = 12.0;
/// Sunset at the scene's latitude and declination: the sun under a degree above the horizon.
const SUNSET: f64 = 18.5;

/// The direction the sun travels in the script log line of the step at `at`
/// (`AT: ... light 0 directional towards [x, y, z]`).
fn logged_sun(log: &str, at: &str) -> [f64; 3] {
    let line = log
        .lines()
        .find(|l| l.starts_with(at))
        .unwrap_or_else(|| panic!("no line from the step at {at} in:\n{log}"));
    let list = line
        .split("light 0 directional towards [")
        .nth(1)
        .and_then(|rest| rest.split(']').next())
        .unwrap_or_else(|| panic!("no sun in {line:?}"));
    let v: Vec<f64> = list
        .split(',')
        .map(|n| n.trim().parse().unwrap_or_else(|e| panic!("{n:?}: {e}")))
        .collect();
    v.try_into()
        .unwrap_or_else(|v| panic!("{v:?} is not a vector"))
}

fn assert_near(got: [f64; 3], want: [f64; 3], what: &str) {
    let off = (0..3).map(|i| (got[i] - want[i]).abs()).fold(0.0, f64::max);
    assert!(off < 1e-9, "{what}: {got:?} against {want:?}");
}

/// Mean sRGB red, green and blue (0 to 255) of the top quarter of an image: sky only (the
/// camera looks a few degrees up at towers that reach a few degrees above the horizon).
fn sky_mean(path: &std::path::Path) -> [f64; 3] {
    let (w, h, pixels) = rgb(path);
    let rows = (h / 4).max(1) as usize;
    let top = &pixels[..rows * w as usize * 3];
    let mut sum = [0.0; 3];
    for px in top.chunks_exact(3) {
        for c in 0..3 {
            sum[c] += f64::from(px[c]);
        }
    }
    sum.map(|s| s / (top.len() / 3) as f64)
}

#[test]
fn time_of_day_steps_move_the_sun_along_its_path_and_change_the_sky() {
    let dir = copied_root("view_time_of_day");
    let scene = epigraph_scene::load(&dir.join(SCENE)).unwrap_or_else(|e| panic!("{e}"));
    let tuple = |v: glam::DVec3| format!("({:?}, {:?}, {:?})", v.x, v.y, v.z);
    let (p, t) = (tuple(scene.camera.position), tuple(scene.camera.target));
    script(
        &dir,
        &format!(
            "(steps: [
    (frame: 1, do: TimeOfDay({NOON:?})),
    (frame: 3, do: Screenshot(\"out/noon.png\")),
    (frame: 3, do: Camera(position: {p}, target: {t})),
    (frame: 3, do: MoveLight(by: (0.0, 0.0, 0.0))),
    (frame: 3, do: TimeOfDay({SUNSET:?})),
    (frame: 5, do: Screenshot(\"out/sunset.png\")),
])"
        ),
    );
    let out = on_copy(
        &dir,
        "view",
        SIZE,
        &["--scene", SCENE, "--script", "script.ron"],
    );
    assert_success(&out);
    let log = stderr(&out);

    // The sun travels away from where the day's path puts it at those hours.
    let path: SunPath = scene.atmosphere.expect("an atmosphere").sun_path;
    let travels = |hours: f64| (-path.towards_sun(hours)).to_array();
    assert!(log.contains("script.ron:2:5: time of day 12 h: "), "{log}");
    assert_near(logged_sun(&log, "script.ron:2:5:"), travels(NOON), "noon");
    assert_near(
        logged_sun(&log, "script.ron:6:5:"),
        travels(SUNSET),
        "sunset",
    );
    // Noon, worked by hand: due south (+z), 90 degrees less the latitude plus the
    // declination above the horizon.
    assert!(
        path.latitude > path.declination,
        "the noon sun stands south"
    );
    let up = 90f64.to_radians() - path.latitude + path.declination;
    let by_hand = [0.0, -up.sin(), -up.cos()];
    assert_near(logged_sun(&log, "script.ron:2:5:"), by_hand, "noon by hand");
    // A camera move afterwards keeps the sun where the time of day put it.
    assert_near(
        logged_sun(&log, "script.ron:5:5:"),
        travels(NOON),
        "after the camera move",
    );
    let low = path.elevation(SUNSET).to_degrees();
    assert!(
        low > 0.0 && low < 1.0,
        "the sun at {SUNSET} h is {low} degrees up"
    );

    // The frame at noon is render's of the scene file with its time of day at noon.
    let text = std::fs::read_to_string(dir.join(SCENE)).expect("scene");
    let at_noon = text.replacen("time_of_day: 17.5", "time_of_day: 12.0", 1);
    assert_ne!(at_noon, text, "the scene's time_of_day line was not found");
    std::fs::write(dir.join("graphs/scenes/noon.ron"), at_noon).expect("writes");
    render_at(&dir, "graphs/scenes/noon.ron", SIZE, "out/noon_render.png");
    let image = |name: &str| rgb(&dir.join(name)).2;
    let db = psnr(&image("out/noon.png"), &image("out/noon_render.png"));
    eprintln!("noon: PSNR {db:.2} dB against render");
    assert!(db >= 40.0, "noon: PSNR {db:.2} dB against render");

    // The noon sky is bright and blue; at sunset it is dimmer, and less blue.
    let noon = sky_mean(&dir.join("out/noon.png"));
    let sunset = sky_mean(&dir.join("out/sunset.png"));
    eprintln!("sky mean sRGB: noon {noon:?}, sunset {sunset:?}");
    let brightness = |c: [f64; 3]| c.iter().sum::<f64>() / 3.0;
    let blueness = |c: [f64; 3]| c[2] / c.iter().sum::<f64>().max(1e-9);
    assert!(
        noon[2] > noon[0] && noon[2] > noon[1],
        "the noon sky is not blue: {noon:?}"
    );
    // Measured on lavapipe: noon [99.6, 132.4, 168.8], sunset [68.1, 66.6, 77.2] (and at
    // 19.5 h, the sun 10 degrees down, black).
    assert!(
        brightness(noon) > 1.5 * brightness(sunset),
        "the noon sky {noon:?} is not half again as bright as the sunset sky {sunset:?}"
    );
    assert!(
        blueness(noon) > blueness(sunset),
        "the noon sky {noon:?} is not bluer than the sunset sky {sunset:?}"
    );
}
