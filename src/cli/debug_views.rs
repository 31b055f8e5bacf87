//! `epigraph debug-views --scene S [--size WxH] [--profile P] --out DIR`: renders one
//! epipolar frame and writes its sample classification, slice end points and fix-up mask.

use super::console::Out;
use super::frame_setup::{load_scene, param_set};
use super::graph_args::ParamArgs;
use super::numbers::at_least_one;
use super::output::{check_dir, write_atomically};
use super::pixel_check::check_frame;
use clap::Args;
use epigraph_frame::debug_views::debug_views;
use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_resources::{save_png, Readback, ToneMap};
use std::path::{Path, PathBuf};

/// Arguments of `debug-views`.
#[derive(Args, Debug, Clone)]
pub struct DebugViewsArgs {
    /// Scene file, e.g. graphs/scenes/spot_colonnade.ron.
    #[arg(long)]
    pub scene: PathBuf,
    /// Host graph file.
    #[arg(long, default_value = "graphs/frame.ron")]
    pub graph: PathBuf,
    /// Screen size WxH.
    #[arg(long, value_name = "WxH", default_value = "256x144")]
    pub size: String,
    /// Profile whose parameter values to apply.
    #[arg(long)]
    pub profile: Option<String>,
    /// Profile file.
    #[arg(long, default_value = "graphs/profiles.ron")]
    pub profiles: PathBuf,
    /// Parameter override name=value (repeatable); wins over the profile and --size.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Draw the line of every k-th slice in the end-point view.
    #[arg(long, default_value_t = 8, value_parser = at_least_one)]
    pub line_every: usize,
    /// Output directory (created).
    #[arg(long)]
    pub out: PathBuf,
}

fn write(image: &Readback, dir: &Path, name: &str, out: &mut Out) -> Result<(), String> {
    let path = dir.join(name);
    write_atomically(&path, |tmp| {
        save_png(image, tmp, ToneMap::Clamp { exposure: 1.0 }).map_err(|e| e.to_string())
    })?;
    out.line(format_args!("wrote {}", path.display()));
    Ok(())
}

/// Renders the scene with the `epipolar` variant and writes the four views.
pub fn run(args: &DebugViewsArgs, out: &mut Out) -> Result<(), String> {
    check_dir("--out", &args.out)?;
    let scene = load_scene(&args.scene)?;
    let params = param_set(&ParamArgs {
        profile: args.profile.clone(),
        profiles: args.profiles.clone(),
        size: Some(args.size.clone()),
        set: args.set.clone(),
    })?;
    let variant = Variant::by_name("epipolar").map_err(|e| e.to_string())?;
    let mut spec = FrameSpec::new(Path::new("."), variant);
    spec.graph = args.graph.clone();
    spec.params = params;
    let plan = spec.compile(&scene).map_err(|e| e.to_string())?;
    let gpu = open_gpu(plan.features).map_err(|e| e.to_string())?;
    let mut driver = FrameDriver::new(&gpu, &scene, &spec).map_err(|e| e.to_string())?;
    driver.run_frame().map_err(|e| e.to_string())?;
    check_frame(&driver)?;
    let views = debug_views(&driver, args.line_every).map_err(|e| e.to_string())?;
    write(&views.samples_screen, &args.out, "samples_screen.png", out)?;
    write(
        &views.samples_epipolar,
        &args.out,
        "samples_epipolar.png",
        out,
    )?;
    write(&views.end_points, &args.out, "slice_end_points.png", out)?;
    write(&views.fixup_mask, &args.out, "fixup_mask.png", out)?;
    let c = views.counts;
    out.line(format_args!(
        "samples: {} ray-marched, {} interpolated, {} invalid; {} pixels fixed up",
        c.marched, c.interpolated, c.invalid, c.fixed_up
    ));
    Ok(())
}
