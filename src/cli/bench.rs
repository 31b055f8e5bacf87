//! `epigraph bench`: every variant x profile on every scene, timed after a warm-up (GPU
//! timestamps or per-pass wall clock, and always the frame's wall clock), timed against the
//! brute force of the same profile and measured against one ground truth per scene and size
//! (the brute force with the largest shadow map); writes CSV, JSON and two charts.

use super::bench_charts::{ensure_font, speed_accuracy_chart, stages_chart};
use super::bench_measure::{measure, Clock, Measured};
use super::bench_report::{print_table, write_csv, write_json, BenchRow};
use super::console::Out;
use super::frame_setup::{load_scene, param_set};
use super::graph_args::ParamArgs;
use super::limit_args::LimitArgs;
use super::numbers::at_least_one;
use super::output::{check_dir, write_atomically};
use clap::Args;
use epigraph_frame::metrics::compare;
use epigraph_frame::variant::Method;
use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant, VARIANTS};
use epigraph_graph::source::load_ron;
use epigraph_graph::ParamSet;
use epigraph_resources::gpu::describe;
use epigraph_resources::{Gpu, Readback};
use epigraph_scene::Scene;
use indicatif::{ProgressBar, ProgressStyle};
use std::collections::hash_map::Entry;
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

/// Arguments of `epigraph bench`.
#[derive(Args, Debug, Clone)]
pub struct BenchArgs {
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
    /// Output directory.
    #[arg(long, default_value = "out/bench")]
    pub out: PathBuf,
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

/// One scene x profile x variant to run.
struct Run {
    scene: usize,
    profile: String,
    variant: &'static Variant,
    /// Whether it becomes a row (references needed by a requested variant run anyway).
    reported: bool,
}

/// Runs everything and writes `results.csv`, `results.json`, `speed_accuracy.png` and
/// `stages.png` under `--out`.
pub fn run(args: &BenchArgs, out: &mut Out) -> Result<(), String> {
    check_dir("--out", &args.out)?;
    // The charts' font, before a long bench rather than after it.
    ensure_font()?;
    let scenes = select_scenes(args)?;
    let profiles = with_sweep(select_profiles(args)?, args.sweep.as_deref())?;
    let requested = select_variants(args)?;
    let namespaces = profile_namespaces(&args.profiles_file)?;
    let runs = plan_runs(&scenes, &profiles, &requested, &namespaces);
    if runs.iter().all(|r| !r.reported) {
        return Err("nothing to run: no selected variant applies to the selected scenes".into());
    }
    let first = &runs[0];
    let spec = run_spec(args, &profiles_params(args, &first.profile)?, first.variant)?;
    let plan = spec
        .compile(&scenes[first.scene].1)
        .map_err(|e| e.to_string())?;
    let gpu = open_gpu(plan.features).map_err(|e| e.to_string())?;
    let adapter = describe(&gpu.info);
    let bar = progress(runs.len() as u64);
    let mut references: HashMap<(usize, String, &str), Measured> = HashMap::new();
    let mut truths: HashMap<(usize, &str), Readback> = HashMap::new();
    let mut rows = Vec::new();
    for run in &runs {
        let (name, scene) = &scenes[run.scene];
        let label = format!("{name} {} {}", run.profile, run.variant.name);
        bar.set_message(label.clone());
        let params = profiles_params(args, &run.profile)?;
        let spec = run_spec(args, &params, run.variant)?;
        let measured = measure(&gpu, scene, &spec, (args.warmup, args.frames), args.clock)
            .map_err(|e| format!("{label}: {e}"))?;
        let key = (run.scene, run.profile.clone(), run.variant.reference().name);
        if run.reported {
            let reference = match references.get(&key) {
                Some(r) => r,
                None if run.variant.name == key.2 => &measured,
                None => return Err(format!("{name}: no {} reference was rendered", key.2)),
            };
            let truth = match truths.entry((run.scene, run.variant.reference().name)) {
                Entry::Occupied(e) => e.into_mut(),
                Entry::Vacant(e) => e.insert(
                    ground_truth(args, &gpu, scene, run.variant.reference())
                        .map_err(|e| format!("{name} ground truth: {e}"))?,
                ),
            };
            let error = compare(&measured.radiance, truth)
                .ok_or_else(|| format!("{name}: the ground truth has another size"))?;
            if !error.rmse.is_finite() {
                return Err(format!(
                    "{label}: the error against {} is not finite",
                    key.2
                ));
            }
            rows.push(BenchRow {
                scene: name.clone(),
                variant: run.variant.name.to_owned(),
                profile: run.profile.clone(),
                width: measured.screen[0],
                height: measured.screen[1],
                frames: args.frames,
                frame_ms: measured.frame_ms,
                time_vs_brute_force: ratio(measured.frame_ms, reference.frame_ms),
                wall_ms: measured.wall_ms,
                wall_vs_brute_force: measured.wall_ms / reference.wall_ms,
                scatter_ms: measured.scatter_ms,
                scatter_vs_brute_force: ratio(measured.scatter_ms, reference.scatter_ms),
                error,
                truth_shadow: args.truth_shadow,
                truth_substeps: args.truth_substeps,
                bytes: measured.bytes,
                stages: measured.stages.clone(),
                passes: measured.passes.clone(),
            });
        }
        if run.variant.brute_force {
            references.insert((run.scene, run.profile.clone(), run.variant.name), measured);
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    write_outputs(args, &rows, &adapter, out)
}

fn write_outputs(
    args: &BenchArgs,
    rows: &[BenchRow],
    adapter: &str,
    out: &mut Out,
) -> Result<(), String> {
    let file = |name: &str| args.out.join(name);
    write_csv(rows, &file("results.csv"))?;
    write_json(rows, adapter, args.clock, &file("results.json"))?;
    write_atomically(&file("speed_accuracy.png"), |tmp| {
        speed_accuracy_chart(rows, args.clock, tmp)
    })?;
    write_atomically(&file("stages.png"), |tmp| {
        stages_chart(rows, args.clock, tmp)
    })?;
    print_table(rows, adapter, args.clock, out);
    out.line(format_args!(
        "wrote {} (results.csv, results.json, speed_accuracy.png, stages.png)",
        args.out.display()
    ));
    Ok(())
}

/// The brute force `reference` at --size with a `--truth-shadow` shadow map and
/// `--truth-substeps` steps a texel (and --set), one
/// frame: what every row of the scene is measured against.
fn ground_truth(
    args: &BenchArgs,
    gpu: &Gpu,
    scene: &Scene,
    reference: &'static Variant,
) -> Result<Readback, String> {
    let params = param_set(&ParamArgs {
        profile: None,
        profiles: args.profiles_file.clone(),
        size: Some(args.size.clone()),
        set: args.set.clone(),
    })?
    .with("shadow.size", f64::from(args.truth_shadow))
    .with("brute.substeps", f64::from(args.truth_substeps));
    let spec = run_spec(args, &params, reference)?;
    let mut driver = FrameDriver::new(gpu, scene, &spec).map_err(|e| e.to_string())?;
    driver.run_frame().map_err(|e| e.to_string())?;
    driver.radiance().map_err(|e| e.to_string())
}

fn ratio(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    Some(a? / b?)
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
fn profiles_params(args: &BenchArgs, label: &str) -> Result<ParamSet, String> {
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

/// Every profile once per value of `sweep` (`NAME=V1,V2,...`), labelled `profile NAME=V`.
fn with_sweep(profiles: Vec<String>, sweep: Option<&str>) -> Result<Vec<String>, String> {
    let Some(sweep) = sweep else {
        return Ok(profiles);
    };
    let bad = || format!("--sweep `{sweep}`: expected NAME=V1,V2,... with numbers");
    let (name, values) = sweep.split_once('=').ok_or_else(bad)?;
    let values: Vec<&str> = values.split(',').map(str::trim).collect();
    if name.trim().is_empty() || values.iter().any(|v| v.parse::<f64>().is_err()) {
        return Err(bad());
    }
    Ok(profiles
        .iter()
        .flat_map(|p| {
            values
                .iter()
                .map(move |v| format!("{p} {}={v}", name.trim()))
        })
        .collect())
}

/// Every scene x profile x variant, references first where a requested variant needs one;
/// a profile that sets only one method's parameters (`froxel_16x64`, `march_64`) runs only
/// that method's variants, since it would leave every other variant at its defaults.
fn plan_runs(
    scenes: &[(String, Scene)],
    profiles: &[String],
    requested: &[&'static Variant],
    namespaces: &HashMap<String, Method>,
) -> Vec<Run> {
    let mut runs = Vec::new();
    for (s, (_, scene)) in scenes.iter().enumerate() {
        let applies = |v: &Variant| !v.uncolored || scene.glass.is_some();
        for profile in profiles {
            let base = profile.split_once(' ').map_or(profile.as_str(), |(p, _)| p);
            let method = namespaces.get(base).copied();
            let wanted: Vec<&Variant> = requested
                .iter()
                .copied()
                .filter(|v| applies(v) && method.is_none_or(|m| same_graph(m, v.method)))
                .collect();
            for variant in VARIANTS {
                let reported = wanted.contains(&variant);
                let needed = wanted.iter().any(|w| w.reference() == variant);
                if reported || needed {
                    runs.push(Run {
                        scene: s,
                        profile: profile.clone(),
                        variant,
                        reported,
                    });
                }
            }
        }
    }
    runs
}

fn select_scenes(args: &BenchArgs) -> Result<Vec<(String, Scene)>, String> {
    let mut names = args.scenes.clone();
    if names.is_empty() {
        names = scene_names(&args.scene_dir)?;
    }
    names
        .iter()
        .map(|name| {
            let path = args.scene_dir.join(format!("{name}.ron"));
            if !epigraph_source::file_exists(&path) {
                let known = scene_names(&args.scene_dir).unwrap_or_default().join(", ");
                return Err(format!(
                    "--scenes: no scene `{name}` in {}; expected one of: {known}",
                    args.scene_dir.display()
                ));
            }
            Ok((name.clone(), load_scene(&path)?))
        })
        .collect()
}

fn scene_names(dir: &Path) -> Result<Vec<String>, String> {
    // The shipped scenes answer where the folder is not on disk, as every file read does.
    let paths: Vec<PathBuf> = match std::fs::read_dir(dir) {
        Ok(entries) => entries.filter_map(|e| e.ok()).map(|e| e.path()).collect(),
        Err(_) if dir.is_relative() && !dir.exists() => epigraph_source::bundled_paths()
            .into_iter()
            .map(PathBuf::from)
            .filter(|p| p.parent() == Some(dir))
            .collect(),
        Err(e) => return Err(format!("{}: {e}", dir.display())),
    };
    let mut names: Vec<String> = paths
        .into_iter()
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .collect();
    names.sort();
    Ok(names)
}

fn select_profiles(args: &BenchArgs) -> Result<Vec<String>, String> {
    if !args.profiles.is_empty() {
        for p in &args.profiles {
            profiles_params(args, p)?;
        }
        return Ok(args.profiles.clone());
    }
    profile_names(&args.profiles_file)
}

/// The profile file's shape, for its names.
#[derive(serde::Deserialize)]
struct ProfileFile {
    #[allow(dead_code)]
    version: u32,
    profiles: BTreeMap<String, BTreeMap<String, f64>>,
}

/// The profiles whose every parameter belongs to one method's graph (`froxel.*` to the
/// froxel grid, `march.*` to the march), by name.
fn profile_namespaces(path: &Path) -> Result<HashMap<String, Method>, String> {
    let (file, _) = load_ron::<ProfileFile>(path).map_err(|e| e.to_string())?;
    let of = |key: &str| match key.split_once('.') {
        Some(("froxel", _)) => Some(Method::Froxel),
        Some(("march", _)) => Some(Method::March),
        _ => None,
    };
    Ok(file
        .profiles
        .into_iter()
        .filter_map(|(name, values)| {
            let mut methods = values.keys().map(|k| of(k));
            let first = methods.next()??;
            methods.all(|m| m == Some(first)).then_some((name, first))
        })
        .collect())
}

/// Whether two methods run the same graph (the march at full and at half resolution do).
fn same_graph(a: Method, b: Method) -> bool {
    let graph = |m| match m {
        Method::MarchHalf => Method::March,
        other => other,
    };
    graph(a) == graph(b)
}

/// The profile names of a profile file, sorted; syntax errors are positioned.
fn profile_names(path: &Path) -> Result<Vec<String>, String> {
    let (file, _) = load_ron::<ProfileFile>(path).map_err(|e| e.to_string())?;
    Ok(file.profiles.into_keys().collect())
}

fn select_variants(args: &BenchArgs) -> Result<Vec<&'static Variant>, String> {
    if args.variants.is_empty() {
        return Ok(VARIANTS.iter().collect());
    }
    args.variants
        .iter()
        .map(|v| Variant::by_name(v).map_err(|e| format!("--variants: {e}")))
        .collect()
}

fn progress(runs: u64) -> ProgressBar {
    let bar = ProgressBar::new(runs);
    if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} runs {elapsed} {msg}") {
        bar.set_style(style);
    }
    bar
}

#[cfg(test)]
mod tests {
    use super::with_sweep;

    #[test]
    fn a_sweep_labels_every_profile_once_per_value() {
        let profiles = vec!["low".to_owned(), "balanced".to_owned()];
        assert_eq!(
            with_sweep(profiles.clone(), Some("minmax_build=0, 2")).unwrap(),
            [
                "low minmax_build=0",
                "low minmax_build=2",
                "balanced minmax_build=0",
                "balanced minmax_build=2"
            ]
        );
        assert_eq!(with_sweep(profiles.clone(), None).unwrap(), profiles);
        for bad in ["minmax_build", "=1", "minmax_build=1,x"] {
            assert_eq!(
                with_sweep(profiles.clone(), Some(bad)).unwrap_err(),
                format!("--sweep `{bad}`: expected NAME=V1,V2,... with numbers")
            );
        }
    }
}
