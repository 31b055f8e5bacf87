//! `epigraph render`: one scene through the frame graph to a PNG (and linear EXRs), with a
//! per-pass timing and memory table.

use super::console::Out;
use super::frame_files::FrameFiles;
use super::frame_setup::{binding_mode, load_scene, param_set, timing_table};
use super::graph_args::ParamArgs;
use super::limit_args::LimitArgs;
use super::numbers::at_least_one;
use super::output::{check_output, write_atomically, Kind};
use super::pixel_check::check_frame;
use clap::Args;
use epigraph_frame::timing::pass_medians;
use epigraph_frame::{open_gpu, FrameDriver, FrameError, FrameSpec, Variant};
use epigraph_resources::gpu::describe;
use epigraph_resources::ExecError;
use epigraph_resources::{save_exr, save_png, Gpu, Readback, ToneMap};
use epigraph_scene::Scene;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};

/// Arguments of `epigraph render`; every one has a default, so no argument renders the
/// spot-light colonnade.
#[derive(Args, Debug, Clone)]
pub struct RenderArgs {
    /// Scene, graph, shaders and variant.
    #[command(flatten)]
    pub files: FrameFiles,
    /// Profile, size (default: the profile's, else 640x360) and overrides.
    #[command(flatten)]
    pub params: ParamArgs,
    /// Another device's limits and an allocation budget.
    #[command(flatten)]
    pub limits: LimitArgs,
    /// Tone-mapped PNG of the back buffer.
    #[arg(long, default_value = "out/render.png")]
    pub out: PathBuf,
    /// Linear float EXRs: FILE.exr the final radiance, FILE.inscatter.exr the inscattering.
    #[arg(long, value_name = "FILE.exr")]
    pub exr: Option<PathBuf>,
    /// Frames to run (the images are the last one's; the table gives medians).
    #[arg(long, default_value_t = 1, value_parser = at_least_one)]
    pub frames: usize,
}

/// Renders and writes the images; the error text is positioned where the input is at fault.
pub fn run(args: &RenderArgs, out: &mut Out) -> Result<(), String> {
    check_outputs(args)?;
    let scene = load_scene(&args.files.scene)?;
    let params = param_set(&args.params)?;
    let variant = match &args.files.variant {
        Some(name) => Variant::by_name(name).map_err(|e| e.to_string())?,
        None => Variant::by_name("epipolar").map_err(|e| e.to_string())?,
    };
    let spec = FrameSpec {
        graph: args.files.graph.clone(),
        shader_root: args.files.shaders.clone(),
        variant,
        params,
        limits: args.limits.limits().map_err(|e| e.to_string())?,
    };
    let plan = spec.compile(&scene).map_err(|e| e.to_string())?;
    let gpu = open_gpu(plan.features).map_err(|e| e.to_string())?;
    let mut driver = match (FrameDriver::new(&gpu, &scene, &spec), &args.files.variant) {
        (Ok(d), _) => d,
        // A binding mode the environment names wrongly fails every variant alike.
        (Err(FrameError::Exec(ExecError::UniformBinding(e))), _) => return Err(e),
        (Err(FrameError::Exec(e)), None) => fallback(&gpu, &scene, &spec, &e.to_string())?,
        (Err(e), _) => return Err(e.to_string()),
    };
    let frames = args.frames;
    let bar = progress(frames as u64);
    let stats = driver
        .run_frames(frames, |_| bar.inc(1))
        .map_err(|e| e.to_string())?;
    bar.finish_and_clear();
    check_frame(&driver)?;
    write_outputs(&driver, args, out)?;
    let [w, h] = driver.screen();
    out.line(format_args!(
        "rendered {} with {} ({}x{}, {frames} frame{}) on {}, {}, GPU timestamps",
        args.files.scene.display(),
        driver.variant().name,
        w,
        h,
        if frames == 1 { "" } else { "s" },
        describe(&gpu.info),
        binding_mode(&gpu)
    ));
    out.text(timing_table(driver.plan(), &pass_medians(&stats), frames));
    Ok(())
}

/// The default variant did not build: say why and render the reference instead.
fn fallback(gpu: &Gpu, scene: &Scene, spec: &FrameSpec, why: &str) -> Result<FrameDriver, String> {
    eprintln!("the epipolar variant does not run here ({why}); rendering brute_force");
    let spec = FrameSpec {
        variant: Variant::by_name("brute_force").map_err(|e| e.to_string())?,
        ..spec.clone()
    };
    FrameDriver::new(gpu, scene, &spec).map_err(|e| e.to_string())
}

/// A bar on a terminal for more than one frame; hidden otherwise.
fn progress(frames: u64) -> ProgressBar {
    if frames < 2 {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(frames);
    if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} frames {elapsed}") {
        bar.set_style(style);
    }
    bar
}

/// The PNG and EXR paths, checked before anything is read or rendered.
fn check_outputs(args: &RenderArgs) -> Result<(), String> {
    check_output("--out", &args.out, Kind::Png)?;
    if let Some(exr) = &args.exr {
        check_output("--exr", exr, Kind::Exr)?;
        check_output("--exr", &inscatter_path(exr), Kind::Exr)?;
    }
    Ok(())
}

fn write_outputs(driver: &FrameDriver, args: &RenderArgs, out: &mut Out) -> Result<(), String> {
    let image = driver.final_image().map_err(|e| e.to_string())?;
    write_atomically(&args.out, |tmp| {
        save_png(&image, tmp, ToneMap::Clamp { exposure: 1.0 }).map_err(|e| e.to_string())
    })?;
    out.line(format_args!("wrote {}", args.out.display()));
    if let Some(exr) = &args.exr {
        let radiance = driver.radiance().map_err(|e| e.to_string())?;
        write_exr(&radiance, exr)?;
        let inscatter_path = inscatter_path(exr);
        let inscatter = driver.inscatter().map_err(|e| e.to_string())?;
        write_exr(&inscatter, &inscatter_path)?;
        out.line(format_args!(
            "wrote {} and {}",
            exr.display(),
            inscatter_path.display()
        ));
    }
    Ok(())
}

fn write_exr(image: &Readback, path: &Path) -> Result<(), String> {
    write_atomically(path, |tmp| save_exr(image, tmp).map_err(|e| e.to_string()))
}

/// `a/b.exr` -> `a/b.inscatter.exr`.
pub fn inscatter_path(exr: &Path) -> PathBuf {
    let stem = exr
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    exr.with_file_name(format!("{stem}.inscatter.exr"))
}
