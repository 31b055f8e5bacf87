//! `epigraph stability`: every failure case of docs/technique.md section 7 swept on the GPU; a CSV
//! row per case and position, the worst frame of each case as PNGs, and a non-zero exit when
//! any row fails its bound.

use super::console::Out;
use super::frame_setup::{binding_mode, param_set};
use super::graph_args::ParamArgs;
use super::numbers::{at_least_one, finite_bound};
use super::output::{check_dir, write_atomically, write_file};
use clap::Args;
use epigraph_frame::stability::report::{csv, summary, Row};
use epigraph_frame::stability::run::{base_scene, WorstFrame};
use epigraph_frame::stability::{bounds, run_all, Bounds, Settings, CASES};
use epigraph_frame::{open_gpu, FrameSpec, Variant};
use epigraph_graph::plan::Features;
use epigraph_resources::gpu::describe;
use epigraph_resources::{save_png, ToneMap};
use std::path::{Path, PathBuf};

/// Arguments of `epigraph stability`.
#[derive(Args, Debug, Clone)]
pub struct StabilityArgs {
    /// Screen size WxH (default: the profile's).
    #[arg(long, value_name = "WxH")]
    pub size: Option<String>,
    /// Directory for stability.csv and the worst-frame images.
    #[arg(long, default_value = "out/stability")]
    pub out: PathBuf,
    /// Profile whose parameters and bounds apply.
    #[arg(long, default_value = "lavapipe")]
    pub profile: String,
    /// Profile file.
    #[arg(long, default_value = "graphs/profiles.ron")]
    pub profiles: PathBuf,
    /// Variant held against its brute-force reference.
    #[arg(long, default_value = "epipolar")]
    pub variant: String,
    /// Sweep positions per case.
    #[arg(long, default_value_t = 7, value_parser = at_least_one)]
    pub positions: usize,
    /// Error bound instead of the profile's (inscattering RMSE over the brute-force peak).
    #[arg(long, value_parser = finite_bound)]
    pub error_bound: Option<f64>,
    /// Temporal bound instead of the profile's (variant change over brute-force change).
    #[arg(long, value_parser = finite_bound)]
    pub temporal_bound: Option<f64>,
}

/// Runs every case, writes the outputs, and fails when a row is outside its bounds.
pub fn run(args: &StabilityArgs, out: &mut Out) -> Result<(), String> {
    check_dir("--out", &args.out)?;
    let params = param_set(&ParamArgs {
        profile: Some(args.profile.clone()),
        profiles: args.profiles.clone(),
        size: args.size.clone(),
        set: Vec::new(),
    })?;
    let size = [params.get("screen.w"), params.get("screen.h")].map(|v| v.unwrap_or(1.0) as u32);
    let variant = Variant::by_name(&args.variant).map_err(|e| e.to_string())?;
    let settings = Settings {
        root: PathBuf::from("."),
        variant,
        params,
        size,
        positions: args.positions,
        bounds: chosen_bounds(args, variant),
    };
    let gpu = open_gpu(features(&settings)?).map_err(|e| e.to_string())?;
    let rows: Vec<Row> = run_all(&gpu, &settings, |case, run| match &run.worst {
        Some(worst) => write_worst(&args.out, case.name, settings.variant.name, worst),
        None => Ok(()),
    })?;
    let path = args.out.join("stability.csv");
    write_file(&path, csv(&rows))?;
    out.line(format_args!(
        "{} at {}x{}, profile {}, on {}, {}",
        settings.variant.name,
        size[0],
        size[1],
        args.profile,
        describe(&gpu.info),
        binding_mode(&gpu)
    ));
    out.text(summary(&rows));
    out.line(format_args!(
        "wrote {} and the worst frames",
        path.display()
    ));
    let failed = rows.iter().filter(|r| !r.pass()).count();
    match failed {
        0 => Ok(()),
        n => Err(format!(
            "{n} of {} rows fail their bounds (see {})",
            rows.len(),
            path.display()
        )),
    }
}

/// The variant's bounds at the profile with the command line's on top.
fn chosen_bounds(args: &StabilityArgs, variant: &Variant) -> Bounds {
    let profile = bounds::for_variant(variant, &args.profile);
    Bounds {
        error: args.error_bound.unwrap_or(profile.error),
        temporal: args.temporal_bound.unwrap_or(profile.temporal),
    }
}

/// The features the frame graph declares, from its plan for the first case's scene.
fn features(settings: &Settings) -> Result<Features, String> {
    let scene = base_scene(&CASES[0], settings).map_err(|e| e.to_string())?;
    let spec = FrameSpec {
        params: settings.params.clone(),
        ..FrameSpec::new(&settings.root, settings.variant)
    };
    Ok(spec.compile(&scene).map_err(|e| e.to_string())?.features)
}

/// `DIR/CASE_worst_VARIANT.png` and `DIR/CASE_worst_brute_force.png`, tone-mapped radiance.
fn write_worst(dir: &Path, case: &str, variant: &str, worst: &WorstFrame) -> Result<(), String> {
    let tone = ToneMap::Reinhard { exposure: 1.0 };
    for (name, image) in [(variant, &worst.variant), ("brute_force", &worst.reference)] {
        let path = dir.join(format!("{case}_worst_{name}.png"));
        write_atomically(&path, |tmp| {
            save_png(image, tmp, tone).map_err(|e| e.to_string())
        })?;
    }
    Ok(())
}
