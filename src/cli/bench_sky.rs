//! `epigraph bench-sky`: the atmosphere's tables at every table profile and sky sample count
//! against the brute-force sky, on one scene: each table's build time, the sky's time per
//! frame, the error of its image, a CSV and a speed-against-accuracy chart.

use super::bench_sky_chart::write_sky_chart;
use super::frame_setup::{binding_mode, load_scene};
use super::output::{check_dir, write_file};
use crate::cli::console::Out;
use clap::Args;
use epigraph_frame::metrics::compare;
use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::{FrameStats, Readback};
use epigraph_scene::Scene;
use std::path::PathBuf;

/// Arguments of `bench-sky`.
#[derive(Debug, Clone, Args)]
pub struct BenchSkyArgs {
    /// Scene file whose medium is an atmosphere.
    #[arg(long, default_value = "graphs/scenes/outdoor.ron")]
    pub scene: PathBuf,
    /// Screen size WxH.
    #[arg(long, default_value = "1280x720", value_parser = super::numbers::screen_size)]
    pub size: [u32; 2],
    /// Table profiles, comma-separated (from --profiles-file).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "sky_low,sky_published,sky_high"
    )]
    pub profiles: Vec<String>,
    /// Profile file of the table sizes.
    #[arg(long, default_value = "graphs/sky_profiles.ron")]
    pub profiles_file: PathBuf,
    /// Steps along each sky-view and aerial-perspective ray, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "8,16,30,64")]
    pub samples: Vec<u32>,
    /// Frames timed per run, each after a small camera move (the view-dependent tables are
    /// built again, as in a moving view).
    #[arg(long, default_value_t = 3)]
    pub frames: usize,
    /// Scattering orders past the first the tables add. The brute force scatters once, so
    /// the comparison is like with like at 0 (the default).
    #[arg(long, default_value_t = 0)]
    pub orders: u32,
    /// Output directory: sky.csv and sky_speed_accuracy.png.
    #[arg(long, default_value = "out/bench_sky")]
    pub out: PathBuf,
}

/// One table profile and sample count, measured.
#[derive(Debug, Clone)]
pub struct SkyRow {
    /// Table profile.
    pub profile: String,
    /// Steps a sky-view and aerial-perspective ray.
    pub samples: u32,
    /// Isolated wall-clock ms of each table's build (its first frame), in pass order.
    pub builds: Vec<(String, f64)>,
    /// Median isolated wall-clock ms per frame of a moving view: the view-dependent tables
    /// and the sky pass.
    pub frame_ms: f64,
    /// Median isolated wall-clock ms of the sky pass alone (a still view).
    pub sky_ms: f64,
    /// Median relative luminance error against the brute force, over every pixel.
    pub median_rel: f64,
    /// 99th percentile of it.
    pub p99_rel: f64,
    /// PSNR of the tone-mapped image against the brute force's.
    pub psnr_db: f64,
}

/// The passes of the atmosphere's tables, as the frame graph names them.
const TABLES: [&str; 4] = [
    "sky/atmosphere_transmittance",
    "sky/atmosphere_multiple_scattering",
    "sky/atmosphere_sky_view",
    "sky/atmosphere_aerial_perspective",
];

/// The passes a moving view runs every frame.
const PER_FRAME: [&str; 3] = [
    "sky/atmosphere_sky_view",
    "sky/atmosphere_aerial_perspective",
    "sky/sky",
];

/// Runs the bench and writes its files.
pub fn run(args: &BenchSkyArgs, out: &mut Out) -> Result<(), String> {
    check_dir("--out", &args.out)?;
    let scene = load_scene(&args.scene)?;
    if scene.atmosphere.is_none() {
        return Err(format!(
            "{}: the scene's medium is not an atmosphere; bench-sky measures a sky",
            args.scene.display()
        ));
    }
    let brute = Variant::by_name("brute_force").map_err(|e| e.to_string())?;
    let tables = Variant::by_name("epipolar").map_err(|e| e.to_string())?;
    let size = ParamSet::default()
        .with("screen.w", f64::from(args.size[0]))
        .with("screen.h", f64::from(args.size[1]));
    let reference_spec = spec(brute, size.clone());
    let plan = reference_spec.compile(&scene).map_err(|e| e.to_string())?;
    let gpu = open_gpu(plan.features).map_err(|e| e.to_string())?;
    let (reference, brute_ms) = measure(
        &gpu,
        &scene,
        &reference_spec,
        args.frames,
        &["sky/sky_brute_force"],
    )?;
    let mut rows = Vec::new();
    for profile in &args.profiles {
        let base = ParamSet::profile(&args.profiles_file, profile)
            .map_err(|e| e.to_string())?
            .merged(&size);
        for &samples in &args.samples {
            let params = base
                .clone()
                .with("atmosphere.sky_samples", f64::from(samples))
                .with("atmosphere.orders", f64::from(args.orders));
            let (image, timed) =
                measure(&gpu, &scene, &spec(tables, params), args.frames, &PER_FRAME)?;
            let metrics = compare(&image.0, &reference.0)
                .ok_or("the sky and the brute force differ in size")?;
            let (median_rel, p99_rel) = relative_errors(&image.0, &reference.0);
            rows.push(SkyRow {
                profile: profile.clone(),
                samples,
                builds: image.1,
                frame_ms: timed,
                sky_ms: image.2,
                median_rel,
                p99_rel,
                psnr_db: metrics.psnr_db,
            });
        }
    }
    let csv = to_csv(&rows, brute_ms);
    write_file(&args.out.join("sky.csv"), &csv)?;
    let chart = args.out.join("sky_speed_accuracy.png");
    write_sky_chart(&rows, brute_ms, args.size, &chart)?;
    out.line(format_args!(
        "bench-sky {} at {}x{} on {}, {}; clock: isolated per-pass wall clock",
        args.scene.display(),
        args.size[0],
        args.size[1],
        gpu.info.name,
        binding_mode(&gpu)
    ));
    out.text(csv);
    out.line(format_args!(
        "wrote {} and {}",
        args.out.join("sky.csv").display(),
        chart.display()
    ));
    Ok(())
}

fn spec(variant: &'static Variant, params: ParamSet) -> FrameSpec {
    FrameSpec {
        variant,
        params,
        ..FrameSpec::new(std::path::Path::new("."), variant)
    }
}

/// What one configuration produced: its image, each table's build ms and the sky pass's
/// median ms.
type Measured = (Readback, Vec<(String, f64)>, f64);

/// Runs a first frame (every table built) and `frames` more, each after a 1 cm camera move;
/// returns the last image with the build times, and the median ms of the `timed` passes.
fn measure(
    gpu: &epigraph_resources::Gpu,
    scene: &Scene,
    spec: &FrameSpec,
    frames: usize,
    timed: &[&str],
) -> Result<(Measured, f64), String> {
    let mut driver = FrameDriver::new(gpu, scene, spec).map_err(|e| e.to_string())?;
    let first = driver
        .run_frames_isolated(1, |_| {})
        .map_err(|e| e.to_string())?;
    let builds: Vec<(String, f64)> = TABLES
        .iter()
        .filter_map(|&t| {
            Some((
                t.trim_start_matches("sky/").to_owned(),
                pass_ms(&first[0], t)?,
            ))
        })
        .collect();
    let (mut per_frame, mut sky) = (Vec::new(), Vec::new());
    for k in 0..frames.max(1) {
        let mut camera = scene.camera;
        camera.position.x += 0.01 * (k + 1) as f64;
        camera.target.x += 0.01 * (k + 1) as f64;
        driver
            .set_view(&camera, &driver.scene().light.clone())
            .map_err(|e| e.to_string())?;
        let stats = driver
            .run_frames_isolated(1, |_| {})
            .map_err(|e| e.to_string())?;
        per_frame.push(
            timed
                .iter()
                .filter_map(|t| pass_ms(&stats[0], t))
                .sum::<f64>(),
        );
        sky.push(pass_ms(&stats[0], "sky/sky").unwrap_or(0.0));
    }
    let image = driver.radiance().map_err(|e| e.to_string())?;
    Ok(((image, builds, median(&mut sky)), median(&mut per_frame)))
}

fn pass_ms(stats: &FrameStats, name: &str) -> Option<f64> {
    stats.passes.iter().find(|p| p.name == name)?.wall_ms
}

fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    values.get(values.len() / 2).copied().unwrap_or(0.0)
}

/// Median and 99th percentile over pixels of |Y - Y_ref| / Y_ref, Y the luminance.
fn relative_errors(image: &Readback, reference: &Readback) -> (f64, f64) {
    let c = image.channels as usize;
    let luminance = |d: &[f32], p: usize| {
        0.2126 * f64::from(d[p * c])
            + 0.7152 * f64::from(d[p * c + 1])
            + 0.0722 * f64::from(d[p * c + 2])
    };
    let pixels = image.width as usize * image.height as usize;
    let mut errors: Vec<f64> = (0..pixels)
        .map(|p| {
            let r = luminance(&reference.data, p);
            (luminance(&image.data, p) - r).abs() / r.max(1e-6)
        })
        .collect();
    errors.sort_by(f64::total_cmp);
    let at = |q: f64| errors[((q * pixels as f64).ceil() as usize).clamp(1, pixels) - 1];
    (at(0.5), at(0.99))
}

fn to_csv(rows: &[SkyRow], brute_ms: f64) -> String {
    let mut csv = String::from(
        "profile,samples,transmittance_build_ms,multiple_scattering_build_ms,sky_view_build_ms,\
         aerial_perspective_build_ms,frame_ms,sky_pass_ms,brute_force_ms,speedup,median_rel_err,\
         p99_rel_err,psnr_db\n",
    );
    for r in rows {
        let build = |name: &str| {
            r.builds
                .iter()
                .find(|(n, _)| n.ends_with(name))
                .map_or("-".to_owned(), |(_, ms)| format!("{ms:.3}"))
        };
        csv.push_str(&format!(
            "{},{},{},{},{},{},{:.3},{:.3},{:.3},{:.2},{:.5},{:.5},{:.2}\n",
            r.profile,
            r.samples,
            build("transmittance"),
            build("multiple_scattering"),
            build("sky_view"),
            build("aerial_perspective"),
            r.frame_ms,
            r.sky_ms,
            brute_ms,
            brute_ms / r.frame_ms.max(1e-9),
            r.median_rel,
            r.p99_rel,
            r.psnr_db
        ));
    }
    csv
}
