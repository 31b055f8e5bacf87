//! The outdoor epipolar passes (graphs/epipolar_outdoor.ron) against their per-pixel brute
//! force through every cascade, on the chapter-scale valley with the camera on the ground
//! and in the air, at three times of day (320 x 180, the chapter's high quality at 1280 x
//! 720 with its slices and samples scaled to the screen). Figures print with `--nocapture`.

mod plan_support;

use epigraph_frame::metrics::{compare, reinhard, ErrorMetrics};
use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::{Gpu, Readback};
use epigraph_scene::Scene;
use plan_support::{root, scene};

const SIZE: [u32; 2] = [320, 180];
/// Late morning, afternoon and the low evening sun whose shafts the valley is laid out for.
const HOURS: [f64; 3] = [10.0, 15.0, 17.75];

/// outdoor_hd_high_quality (1024 x 1024 at 1280 x 720) with a quarter of its slices and
/// samples: the same sampling density on a screen a quarter as wide and tall.
fn params() -> ParamSet {
    ParamSet::profile(
        &root().join("graphs/profiles.ron"),
        "outdoor_hd_high_quality",
    )
    .unwrap_or_else(|e| panic!("{e}"))
    .with("screen.w", f64::from(SIZE[0]))
    .with("screen.h", f64::from(SIZE[1]))
    .with("slices", 256.0)
    .with("samples", 256.0)
}

fn driver(gpu: &Gpu, scene: &Scene, variant: &str) -> FrameDriver {
    let variant = Variant::by_name(variant).unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), variant);
    spec.params = params();
    FrameDriver::new(gpu, scene, &spec).unwrap_or_else(|e| panic!("{e}"))
}

fn radiance_at(d: &mut FrameDriver, hours: f64) -> Readback {
    d.set_time_of_day(hours).unwrap_or_else(|e| panic!("{e}"));
    d.run_frame().unwrap_or_else(|e| panic!("{e}"));
    d.radiance().unwrap_or_else(|e| panic!("{e}"))
}

/// PSNR of the tone-mapped rows [from, to) alone.
fn rows_psnr(a: &Readback, b: &Readback, from: u32, to: u32) -> f64 {
    let (c, w) = (a.channels as usize, a.width as usize);
    let mut sq = 0.0;
    let mut n = 0.0;
    for y in from as usize..to as usize {
        for x in 0..w {
            for k in 0..3 {
                let i = (y * w + x) * c + k;
                let t = reinhard(f64::from(a.data[i])) - reinhard(f64::from(b.data[i]));
                sq += t * t;
                n += 1.0;
            }
        }
    }
    10.0 * (n / sq).log10()
}

#[test]
fn high_quality_is_within_45_db_of_the_brute_force_on_the_ground_and_in_the_air() {
    let first = scene("valley");
    let variant = Variant::by_name("epipolar").unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), variant);
    spec.params = params();
    let plan = spec.compile(&first).unwrap_or_else(|e| panic!("{e}"));
    let gpu = open_gpu(plan.features)
        .unwrap_or_else(|e| panic!("no GPU adapter for the outdoor test: {e}"));
    for name in ["valley", "valley_air"] {
        let s = scene(name);
        let mut brute = driver(&gpu, &s, "brute_force");
        let mut epi = driver(&gpu, &s, "epipolar");
        for hours in HOURS {
            let reference = radiance_at(&mut brute, hours);
            let image = radiance_at(&mut epi, hours);
            let m: ErrorMetrics = compare(&image, &reference).expect("same size");
            let h = SIZE[1];
            println!(
                "{name:<11} {hours:>5.2} h  PSNR {:.2} dB (rows: top {:.1}, middle {:.1}, bottom {:.1}), p99 {:.4}, over 1/255 {:.2}%",
                m.psnr_db,
                rows_psnr(&image, &reference, 0, h / 3),
                rows_psnr(&image, &reference, h / 3, 2 * h / 3),
                rows_psnr(&image, &reference, 2 * h / 3, h),
                m.p99,
                100.0 * m.frac_over
            );
            assert!(
                m.psnr_db >= 45.0,
                "{name} at {hours} h: PSNR {:.2} dB",
                m.psnr_db
            );
        }
    }
}
