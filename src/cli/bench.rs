//! `epigraph bench`: every variant x profile on every scene, timed after a warm-up (GPU
//! timestamps or per-pass wall clock, and always the frame's wall clock), timed against the
//! brute force of the same profile and measured against one ground truth per scene and size
//! (the brute force with the largest shadow map); writes CSV, JSON and two charts, and with
//! `--light-counts` the charts against light count and report.html.
//! `--suite` runs a suite file instead ([`super::bench_suite_run`]).

use super::bench_charts::{ensure_font, speed_accuracy_chart, stages_chart};
use super::bench_lights::{print_lights_table, with_light_counts};
use super::bench_lights_chart::write_light_charts;
use super::bench_lights_html::lights_report;
use super::bench_measure::{measure, Clock, Measured};
use super::bench_report::{fill_ratios, print_table, write_csv, write_json, BenchEnv, BenchRow};
use super::bench_select::{
    plan_runs, profile_namespaces, select_profiles, select_scenes, select_variants, with_sweep,
};
use super::console::Out;
use super::frame_setup::param_set;
use super::graph_args::ParamArgs;
use super::limit_args::LimitArgs;
use super::numbers::at_least_one;
use super::output::{check_dir, write_atomically, write_file};
use clap::Args;
use epigraph_frame::metrics::compare;
use epigraph_frame::scene_meshes::has_meshes;
use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::gpu::describe;
use epigraph_resources::{Gpu, Readback, UniformBinding};
use epigraph_scene::Scene;
use indicatif::{ProgressBar, ProgressStyle};
use std::collections::hash_map::Entry;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Arguments of `epigraph bench`.
#[derive(Args, Debug, Clone)]
pub struct BenchArgs {
    /// A suite file, `graphs/suites/NAME.ron` by name or a path to a .ron file: its scenes,
    /// variants, profiles, sizes, scene paths, frames, clock and ground truth replace the
    /// selection flags, and the bench writes a self-contained report.html besides the CSV
    /// and JSON.
    #[arg(long, value_name = "NAME|FILE", conflicts_with_all = [
        "scenes", "variants", "profiles", "size", "sweep", "light_counts", "frames", "warmup",
        "clock", "truth_shadow", "truth_substeps",
    ])]
    pub suite: Option<String>,
    /// With --suite: keep the runs whose rows are already under --out/runs (from an
    /// interrupted bench) and run only the others; the report is built from all of them.
    #[arg(long, requires = "suite")]
    pub resume: bool,
    /// Scene names (files in --scene-dir without `.ron`), comma-separated; default all.
    #[arg(long, value_delimiter = ',')]
    pub scenes: Vec<String>,
    /// Variant names, comma-separated; default all (`_uncolored` only for scenes with glass).
    #[arg(long, value_delimiter = ',')]
    pub variants: Vec<String>,
    /// Profile names, comma-separated; default every profile of --profiles-file.
    #[arg(long, value_delimiter = ',')]
    pub profiles: Vec<String>,
    /// Screen size WxH for every run (wins over the profiles' sizes).
    #[arg(long, value_name = "WxH", default_value = "256x144")]
    pub size: String,
    /// Timed frames per run, after the warm-up.
    #[arg(long, default_value_t = 5, value_parser = at_least_one)]
    pub frames: usize,
    /// Untimed frames first.
    #[arg(long, default_value_t = 1)]
    pub warmup: usize,
    /// Output directory (default out/bench, or out/bench/NAME with --suite NAME).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Directory of scene files.
    #[arg(long, default_value = "graphs/scenes")]
    pub scene_dir: PathBuf,
    /// Host graph file.
    #[arg(long, default_value = "graphs/frame.ron")]
    pub graph: PathBuf,
    /// Directory the graph's shader paths are relative to.
    #[arg(long, default_value = "shaders")]
    pub shaders: PathBuf,
    /// Profile file.
    #[arg(long, default_value = "graphs/profiles.ron")]
    pub profiles_file: PathBuf,
    /// Parameter override name=value for every run (repeatable); wins over the profiles.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// One parameter at several values: every profile runs once per value, its rows
    /// labelled `profile NAME=VALUE` (graph variants side by side, e.g. minmax_build=0,1,2).
    #[arg(long, value_name = "NAME=V1,V2,...")]
    pub sweep: Option<String>,
    /// Light counts, comma-separated: every scene runs with its first N lights for each N
    /// (each (scene, N) with its own references and ground truth), rows labelled `lights N`;
    /// adds the charts against light count and report.html. Default: every light.
    #[arg(long, value_name = "N1,N2,...", value_delimiter = ',', value_parser = at_least_one)]
    pub light_counts: Vec<usize>,
    /// Where stage and pass times come from: `timestamps` (GPU timestamps of whole frames)
    /// or `isolated` (each pass submitted and waited for alone, timed by wall clock; slower,
    /// but right where timestamps are not, e.g. lavapipe's around compute dispatches).
    #[arg(long, value_enum, default_value_t = Clock::Timestamps)]
    pub clock: Clock,
    /// Shadow-map size of the ground truth every row's error is measured against: the
    /// brute force (texel-by-texel march, f32 output) rendered once per scene at --size.
    #[arg(long, default_value_t = 4096, value_parser = at_least_one_u32)]
    pub truth_shadow: u32,
    /// March steps per shadow-map texel of the ground truth (1 or 2): two sample the PCF's
    /// slope within each texel.
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(1..=2))]
    pub truth_substeps: u32,
    /// Another device's limits and an allocation budget, for every run.
    #[command(flatten)]
    pub limits: LimitArgs,
}

fn at_least_one_u32(text: &str) -> Result<u32, String> {
    at_least_one(text).and_then(|n| u32::try_from(n).map_err(|e| e.to_string()))
}

impl BenchArgs {
    /// `--out`, else `out/bench`, or `out/bench/NAME` for `--suite NAME` (a path's stem).
    pub fn out_dir(&self) -> PathBuf {
        if let Some(out) = &self.out {
            return out.clone();
        }
        let base = PathBuf::from("out/bench");
        match self
            .suite
            .as_deref()
            .map(Path::new)
            .and_then(Path::file_stem)
        {
            Some(stem) => base.join(stem),
            None => base,
        }
    }
}

/// Runs everything and writes `results.csv`, `results.json`, `speed_accuracy.png` and
/// `stages.png` under `--out`.
pub fn run(args: &BenchArgs, out: &mut Out) -> Result<(), String> {
    if args.suite.is_some() {
        return super::bench_suite_run::run(args, out);
    }
    check_dir("--out", &args.out_dir())?;
    // The charts' font, before a long bench rather than after it.
    ensure_font()?;
    let scenes = with_light_counts(select_scenes(args)?, &args.light_counts)?;
    let profiles = with_sweep(select_profiles(args)?, args.sweep.as_deref())?;
    let requested = select_variants(args)?;
    let namespaces = profile_namespaces(&args.profiles_file)?;
    let of_scenes: Vec<&Scene> = scenes.iter().map(|(_, s)| s).collect();
    let runs = plan_runs(&of_scenes, &profiles, &requested, &namespaces);
    if runs.iter().all(|r| !r.reported) {
        return Err("nothing to run: no selected variant applies to the selected scenes".into());
    }
    let first = &runs[0];
    let gpu = open_for(args, &scenes[first.scene].1, &first.profile, first.variant)?;
    let env = bench_env(&gpu, args.clock)?;
    let bar = progress(runs.len() as u64);
    let mut truths = Truths::default();
    let mut rows = Vec::new();
    for run in &runs {
        let (name, scene) = &scenes[run.scene];
        bar.set_message(format!("{name} {} {}", run.profile, run.variant.name));
        let (row, _) = measure_row(
            args,
            &gpu,
            (name, scene),
            &run.profile,
            run.variant,
            &mut truths,
        )?;
        rows.push(row);
        bar.inc(1);
    }
    bar.finish_and_clear();
    fill_ratios(&mut rows)?;
    let rows: Vec<BenchRow> = rows
        .into_iter()
        .zip(&runs)
        .filter_map(|(row, run)| run.reported.then_some(row))
        .collect();
    write_outputs(args, &rows, &env, out)
}

/// The adapter, opened with the features the plan of one run declares.
pub fn open_for(
    args: &BenchArgs,
    scene: &Scene,
    profile: &str,
    variant: &'static Variant,
) -> Result<Gpu, String> {
    let spec = run_spec(args, &profiles_params(args, profile)?, variant)?;
    let plan = spec.compile(scene).map_err(|e| e.to_string())?;
    open_gpu(plan.features).map_err(|e| e.to_string())
}

/// The adapter, the clock and the uniform binding the executors of `gpu` use.
pub fn bench_env(gpu: &Gpu, clock: Clock) -> Result<BenchEnv, String> {
    Ok(BenchEnv {
        adapter: describe(&gpu.info),
        driver: format!("{} {}", gpu.info.driver, gpu.info.driver_info)
            .trim()
            .to_owned(),
        clock,
        uniform_binding: UniformBinding::for_adapter(&gpu.info)?.name().to_owned(),
    })
}

/// Measures one run and holds it against its scene's ground truth: its row, the ratios to
/// brute force left for [`fill_ratios`], and what it measured.
pub fn measure_row(
    args: &BenchArgs,
    gpu: &Gpu,
    (name, scene): (&str, &Scene),
    profile: &str,
    variant: &'static Variant,
    truths: &mut Truths,
) -> Result<(BenchRow, Measured), String> {
    let label = format!("{name} {profile} {}", variant.name);
    let spec = run_spec(args, &profiles_params(args, profile)?, variant)?;
    let measured = measure(gpu, scene, &spec, (args.warmup, args.frames), args.clock)
        .map_err(|e| format!("{label}: {e}"))?;
    let truth = truths.get(args, gpu, (name, scene), variant.reference())?;
    let error = compare(&measured.radiance, truth)
        .ok_or_else(|| format!("{name}: the ground truth has another size"))?;
    if !error.rmse.is_finite() {
        return Err(format!(
            "{label}: the error against the ground truth is not finite"
        ));
    }
    let row = BenchRow {
        scene: name.to_owned(),
        variant: variant.name.to_owned(),
        profile: profile.to_owned(),
        lights: scene.light_count(),
        width: measured.screen[0],
        height: measured.screen[1],
        frames: args.frames,
        frame_ms: measured.frame_ms,
        time_vs_brute_force: None,
        wall_ms: measured.wall_ms,
        wall_vs_brute_force: f64::NAN,
        scatter_ms: measured.scatter_ms,
        scatter_vs_brute_force: None,
        error,
        truth_shadow: args.truth_shadow,
        truth_substeps: args.truth_substeps,
        bytes: measured.bytes,
        memory: measured.memory,
        scene_path: if measured.raster { "raster" } else { "raycast" }.to_owned(),
        stages: measured.stages.clone(),
        passes: measured.passes.clone(),
    };
    Ok((row, measured))
}

fn write_outputs(
    args: &BenchArgs,
    rows: &[BenchRow],
    env: &BenchEnv,
    out: &mut Out,
) -> Result<(), String> {
    let dir = args.out_dir();
    let file = |name: &str| dir.join(name);
    write_csv(rows, &file("results.csv"))?;
    write_json(rows, env, &file("results.json"))?;
    write_atomically(&file("speed_accuracy.png"), |tmp| {
        speed_accuracy_chart(rows, args.clock, tmp)
    })?;
    write_atomically(&file("stages.png"), |tmp| {
        stages_chart(rows, args.clock, tmp)
    })?;
    print_table(rows, env, out);
    if args.light_counts.is_empty() {
        out.line(format_args!(
            "wrote {} (results.csv, results.json, speed_accuracy.png, stages.png)",
            dir.display()
        ));
        return Ok(());
    }
    let charts = write_light_charts(rows, args.clock, &dir)?;
    let settings = format!(
        "{} frames after {} warm-up at {}; ground truth brute force, {}^2 shadow map, {} step(s) a texel",
        args.frames, args.warmup, args.size, args.truth_shadow, args.truth_substeps
    );
    write_file(
        &file("report.html"),
        lights_report(rows, env, &charts, &settings)?,
    )?;
    print_lights_table(rows, env, out);
    out.line(format_args!(
        "wrote {} (results.csv, results.json, speed_accuracy.png, stages.png, lights_*.png, report.html)",
        dir.display()
    ));
    Ok(())
}

/// The ground truths rendered so far, one per scene, light count, size and reference
/// (colouring).
#[derive(Default)]
pub struct Truths(HashMap<(String, usize, String, &'static str), Readback>);

impl Truths {
    /// The truth of scene `name` (with its lights) at `args`' size, rendered on first use
    /// ([`ground_truth`]).
    pub fn get(
        &mut self,
        args: &BenchArgs,
        gpu: &Gpu,
        (name, scene): (&str, &Scene),
        reference: &'static Variant,
    ) -> Result<&Readback, String> {
        match self.0.entry((
            name.to_owned(),
            scene.light_count(),
            args.size.clone(),
            reference.name,
        )) {
            Entry::Occupied(e) => Ok(e.into_mut()),
            Entry::Vacant(e) => {
                let truth = ground_truth(args, gpu, scene, reference)
                    .map_err(|e| format!("{name} ground truth: {e}"))?;
                Ok(e.insert(truth))
            }
        }
    }
}

/// The brute force `reference` at --size with a `--truth-shadow` shadow map and
/// `--truth-substeps` steps a texel (and --set), its scene passes ray-cast unless the scene
/// brings meshes, one frame: what every row of the scene is measured against.
fn ground_truth(
    args: &BenchArgs,
    gpu: &Gpu,
    scene: &Scene,
    reference: &'static Variant,
) -> Result<Readback, String> {
    let mut params = param_set(&ParamArgs {
        profile: None,
        profiles: args.profiles_file.clone(),
        size: Some(args.size.clone()),
        set: args.set.clone(),
    })?
    .with("shadow.size", f64::from(args.truth_shadow))
    .with("brute.substeps", f64::from(args.truth_substeps));
    if !has_meshes(scene) {
        params = params.with("raster", 0.0);
    }
    let spec = run_spec(args, &params, reference)?;
    let mut driver = FrameDriver::new(gpu, scene, &spec).map_err(|e| e.to_string())?;
    driver.run_frame().map_err(|e| e.to_string())?;
    driver.radiance().map_err(|e| e.to_string())
}

fn run_spec(
    args: &BenchArgs,
    params: &ParamSet,
    variant: &'static Variant,
) -> Result<FrameSpec, String> {
    Ok(FrameSpec {
        graph: args.graph.clone(),
        shader_root: args.shaders.clone(),
        variant,
        params: params.clone(),
        limits: args.limits.limits().map_err(|e| e.to_string())?,
    })
}

/// The parameters of a profile label: the profile, `--set`, then the label's swept value.
pub fn profiles_params(args: &BenchArgs, label: &str) -> Result<ParamSet, String> {
    let (profile, swept) = match label.split_once(' ') {
        Some((profile, swept)) => (profile, Some(swept)),
        None => (label, None),
    };
    let mut set = args.set.clone();
    set.extend(swept.map(str::to_owned));
    param_set(&ParamArgs {
        profile: Some(profile.to_owned()),
        profiles: args.profiles_file.clone(),
        size: Some(args.size.clone()),
        set,
    })
}

/// A progress bar over `runs` runs (drawn on a terminal only).
pub fn progress(runs: u64) -> ProgressBar {
    let bar = ProgressBar::new(runs);
    if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} runs {elapsed} {msg}") {
        bar.set_style(style);
    }
    bar
}
