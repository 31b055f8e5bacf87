//! The atmosphere's tables run once, not every frame: counted over frames of the shipped
//! outdoor scene, each table is dispatched again only when what it reads changes. The
//! transmittance and multiple-scattering tables see the planet alone; the sky view and the
//! aerial perspective also see the camera and the sun. Isolated frames time every pass that
//! runs, so a pass with a wall clock is a pass dispatched (32 x 18, lavapipe).

use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::Gpu;
use epigraph_scene::Scene;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::OnceLock;

const TABLES: [&str; 4] = [
    "sky/atmosphere_transmittance",
    "sky/atmosphere_multiple_scattering",
    "sky/atmosphere_sky_view",
    "sky/atmosphere_aerial_perspective",
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn outdoor() -> Scene {
    epigraph_scene::load(&root().join("graphs/scenes/outdoor.ron"))
        .unwrap_or_else(|e| panic!("{e}"))
}

fn gpu() -> &'static Gpu {
    static GPU: OnceLock<Gpu> = OnceLock::new();
    GPU.get_or_init(|| {
        open_gpu(wgpu::Features::FLOAT32_FILTERABLE | wgpu::Features::FLOAT32_BLENDABLE)
            .unwrap_or_else(|e| panic!("no GPU adapter for the frame test: {e}"))
    })
}

fn driver(scene: &Scene) -> FrameDriver {
    let mut spec = FrameSpec::new(&root(), Variant::by_name("epipolar").unwrap());
    spec.params = ParamSet::default()
        .with("screen.w", 32.0)
        .with("screen.h", 18.0)
        .with("shadow.size", 64.0)
        // The sky pass's tables: the light shafts read the transmittance table alone.
        .with("shafts", 0.0);
    FrameDriver::new(gpu(), scene, &spec).unwrap_or_else(|e| panic!("{e}"))
}

/// Runs one isolated frame and adds each table pass it dispatched to `counts`.
fn frame(driver: &mut FrameDriver, counts: &mut BTreeMap<&'static str, u32>) {
    let stats = driver
        .run_frames_isolated(1, |_| {})
        .unwrap_or_else(|e| panic!("{e}"));
    for table in TABLES {
        let pass = stats[0].passes.iter().find(|p| p.name == table);
        let pass = pass.unwrap_or_else(|| panic!("{table} is not in the plan"));
        *counts.entry(table).or_default() += u32::from(pass.wall_ms.is_some());
    }
}

fn counts(values: [u32; 4]) -> BTreeMap<&'static str, u32> {
    TABLES.into_iter().zip(values).collect()
}

#[test]
fn each_table_is_dispatched_again_only_when_its_inputs_change() {
    let scene = outdoor();
    let mut d = driver(&scene);
    let mut seen = BTreeMap::new();
    // A still view: five frames, every table built once.
    for _ in 0..5 {
        frame(&mut d, &mut seen);
    }
    assert_eq!(seen, counts([1, 1, 1, 1]), "a still view");
    // The camera moves three times: the view's tables follow it, the planet's stay.
    for k in 1..=3 {
        let mut camera = scene.camera;
        camera.position.y += f64::from(k);
        d.set_view(&camera, &d.scene().light.clone())
            .unwrap_or_else(|e| panic!("{e}"));
        frame(&mut d, &mut seen);
    }
    assert_eq!(seen, counts([1, 1, 4, 4]), "a moving camera");
    // The sun moves twice; a frame with nothing new dispatches nothing.
    for hours in [16.0, 18.0] {
        d.set_time_of_day(hours).unwrap_or_else(|e| panic!("{e}"));
        frame(&mut d, &mut seen);
    }
    frame(&mut d, &mut seen);
    assert_eq!(seen, counts([1, 1, 6, 6]), "a moving sun");
    // Another planet's air: every table again, once.
    let mut hazy = d.scene().clone();
    let atmosphere = hazy.atmosphere.as_mut().expect("an atmosphere");
    atmosphere.planet.mie_scattering *= 4.0;
    atmosphere.planet.mie_extinction *= 4.0;
    d.set_scene(gpu(), &hazy).unwrap_or_else(|e| panic!("{e}"));
    frame(&mut d, &mut seen);
    frame(&mut d, &mut seen);
    assert_eq!(seen, counts([2, 2, 7, 7]), "a new atmosphere");
}

#[test]
fn a_time_of_day_without_an_atmosphere_is_an_error_and_nothing_moves() {
    let colonnade = epigraph_scene::load(&root().join("graphs/scenes/spot_colonnade.ron"))
        .unwrap_or_else(|e| panic!("{e}"));
    let mut d = driver(&colonnade);
    let err = d.set_time_of_day(12.0).unwrap_err().to_string();
    assert!(err.contains("not an atmosphere"), "{err}");
    assert_eq!(d.scene().light, colonnade.light);
    let mut sky = driver(&outdoor());
    let before = sky.scene().clone();
    let err = sky.set_time_of_day(24.5).unwrap_err().to_string();
    assert!(err.contains("outside [0, 24]"), "{err}");
    assert_eq!(sky.scene(), &before);
    // A time that places the sun elsewhere turns the light with it.
    sky.set_time_of_day(9.0).unwrap_or_else(|e| panic!("{e}"));
    let a = sky.scene().atmosphere.expect("an atmosphere");
    assert_eq!(a.time_of_day, Some(9.0));
    let towards = a.sun_path.towards_sun(9.0);
    assert!((sky.scene().light.kind.axis() + towards).length() < 1e-12);
    assert!(towards.x > 0.0, "the morning sun is in the east");
}
