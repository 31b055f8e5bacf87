//! `epigraph bench-outdoor`: the outdoor light shafts (graphs/epipolar_outdoor.ron) at the GPU
//! Pro 5 chapter's profiles, with and without min/max trees, against their per-pixel brute
//! force (graphs/brute_force_outdoor.ron), per screen size: the ray march's, the trees' and
//! the whole algorithm's time, the speed-ups the chapter tabulates, the error of the image,
//! the chapter's own figures beside them, a CSV and a chart.

use super::bench_outdoor_accuracy::{accuracy_csv, accuracy_table, load_scenes, run_sweep, Sweep};
use super::bench_outdoor_chart::{chapter, write_outdoor_chart};
use super::frame_setup::{binding_mode, load_scene};
use super::numbers::{at_least_one, screen_size};
use super::output::{check_dir, write_file};
use super::pixel_check::check_frame;
use crate::cli::console::Out;
use clap::Args;
use epigraph_frame::metrics::compare;
use epigraph_frame::stages::stage_of;
use epigraph_frame::timing::pass_medians;
use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::{Gpu, Readback};
use epigraph_scene::Scene;
use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Arguments of `bench-outdoor`.
#[derive(Debug, Clone, Args)]
pub struct BenchOutdoorArgs {
    /// Scene file whose medium is a planet's atmosphere.
    #[arg(long, default_value = "graphs/scenes/valley.ron")]
    pub scene: PathBuf,
    /// Screen sizes WxH, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "1280x720,2560x1600",
        value_parser = screen_size
    )]
    pub sizes: Vec<[u32; 2]>,
    /// Profiles, comma-separated, for every size (default: the chapter's three rows of the
    /// size, `outdoor_*` at 2560x1600 and `outdoor_hd_*` at any other). The brute force uses
    /// the first one's shadow map.
    #[arg(long, value_delimiter = ',')]
    pub profiles: Option<Vec<String>>,
    /// Profile file.
    #[arg(long, default_value = "graphs/profiles.ron")]
    pub profiles_file: PathBuf,
    /// Frames timed per run, after one warm-up frame.
    #[arg(long, default_value_t = 3, value_parser = at_least_one)]
    pub frames: usize,
    /// Parameter override name=value (repeatable); wins over the profiles and the size.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Scenes of the accuracy sweep, comma-separated: the first profile of each
    /// `--accuracy-sizes` size against the brute force at every `--hours` (one frame each).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "graphs/scenes/valley.ron,graphs/scenes/valley_air.ron"
    )]
    pub accuracy_scenes: Vec<PathBuf>,
    /// Hours after midnight of the accuracy sweep, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "10,15,17.75")]
    pub hours: Vec<f64>,
    /// Sizes of the accuracy sweep, comma-separated (each must be one of --sizes; none: no
    /// sweep).
    #[arg(long, value_delimiter = ',', default_value = "1280x720")]
    pub accuracy_sizes: Vec<String>,
    /// Output directory: outdoor.csv, accuracy.csv and outdoor_speed_accuracy.png.
    #[arg(long, default_value = "out/bench_outdoor")]
    pub out: PathBuf,
}

/// The clock every figure is read from, as the console, the CSV and the chart name it.
pub const CLOCK: &str = "isolated per-pass wall clock";

/// The CSV's `clock` column.
const CLOCK_COLUMN: &str = "isolated_wall";

/// One variant's outdoor passes, median isolated wall-clock ms.
#[derive(Debug, Clone, Copy, Default)]
pub struct Timing {
    /// The "ray march" stage.
    pub march_ms: f64,
    /// The "min/max trees" stage (without trees: the slice origins in each cascade alone).
    pub build_ms: f64,
    /// Every `outdoor/` pass.
    pub whole_ms: f64,
}

/// One size and profile, measured.
#[derive(Debug, Clone)]
pub struct OutdoorRow {
    /// Width and height.
    pub size: [u32; 2],
    /// Profile.
    pub profile: String,
    /// `epipolar` (min/max trees).
    pub trees: Timing,
    /// `epipolar_no_trees`.
    pub no_trees: Timing,
    /// Every `outdoor_brute/` pass of the size's brute force.
    pub brute_ms: f64,
    /// PSNR of the trees' radiance against the brute force's (tone-mapped).
    pub psnr_db: f64,
    /// 99th percentile of the per-pixel tone-mapped difference.
    pub p99: f64,
    /// PSNR of the no-trees radiance against the brute force's.
    pub psnr_no_trees_db: f64,
}

impl OutdoorRow {
    /// The brute force's time over the whole algorithm's with trees.
    pub fn speedup_vs_brute(&self) -> f64 {
        self.brute_ms / self.trees.whole_ms
    }

    /// The trees' speed-ups as the chapter gives them: the ray march alone, the ray march
    /// with the tree build, the whole algorithm (no trees over trees).
    pub fn tree_speedups(&self) -> [f64; 3] {
        let (t, n) = (&self.trees, &self.no_trees);
        [
            n.march_ms / t.march_ms,
            (n.march_ms + n.build_ms) / (t.march_ms + t.build_ms),
            n.whole_ms / t.whole_ms,
        ]
    }
}

/// The profiles benched at `size`: `--profiles`, else the chapter's rows of the size.
fn profiles_at(args: &BenchOutdoorArgs, size: [u32; 2]) -> Vec<String> {
    if let Some(list) = &args.profiles {
        return list.clone();
    }
    let prefix = match size {
        [2560, 1600] => "outdoor_",
        _ => "outdoor_hd_",
    };
    ["high_quality", "balanced", "high_performance"]
        .iter()
        .map(|q| format!("{prefix}{q}"))
        .collect()
}

/// Runs the bench and writes its files.
pub fn run(args: &BenchOutdoorArgs, out: &mut Out) -> Result<(), String> {
    check_dir("--out", &args.out)?;
    let scene = load_scene(&args.scene)?;
    if scene.atmosphere.is_none() {
        return Err(format!(
            "{}: the scene's medium is not a planet's atmosphere; bench-outdoor measures the \
             outdoor light shafts, which need one (e.g. graphs/scenes/valley.ron)",
            args.scene.display()
        ));
    }
    let mut overrides = ParamSet::default();
    for s in &args.set {
        overrides.parse_set(s).map_err(|e| e.to_string())?;
    }
    // Every profile is read before any frame runs: a wrong name fails at once.
    let mut plans = Vec::new();
    for &size in &args.sizes {
        let mut of_size = Vec::new();
        for profile in profiles_at(args, size) {
            let params = ParamSet::profile(&args.profiles_file, &profile)
                .map_err(|e| e.to_string())?
                .with("screen.w", f64::from(size[0]))
                .with("screen.h", f64::from(size[1]))
                .merged(&overrides);
            of_size.push((profile, params));
        }
        if of_size.is_empty() {
            return Err("--profiles: no profile named".to_owned());
        }
        plans.push((size, of_size));
    }
    let sweep = Sweep {
        scenes: load_scenes(&args.accuracy_scenes)?,
        hours: &args.hours,
        sizes: sweep_sizes(args, &plans)?,
    };
    let brute = Variant::by_name("brute_force").map_err(|e| e.to_string())?;
    let trees = Variant::by_name("epipolar").map_err(|e| e.to_string())?;
    let no_trees = Variant::by_name("epipolar_no_trees").map_err(|e| e.to_string())?;
    let first = spec(brute, plans[0].1[0].1.clone());
    let plan = first.compile(&scene).map_err(|e| e.to_string())?;
    let gpu = open_gpu(plan.features).map_err(|e| e.to_string())?;
    out.line(format_args!(
        "bench-outdoor {} on {}, {}; clock: {CLOCK} (each pass submitted and waited for \
         alone: lavapipe's GPU timestamps under-report direct compute dispatches); medians \
         over {} frame{} after a warm-up frame",
        args.scene.display(),
        gpu.info.name,
        binding_mode(&gpu),
        args.frames,
        if args.frames == 1 { "" } else { "s" }
    ));
    let mut rows = Vec::new();
    for (size, of_size) in &plans {
        let [w, h] = *size;
        // The chapter's brute force marches the high-quality row's map: the first profile's.
        let label = format!("{w}x{h} brute_force ({})", of_size[0].0);
        let (reference, brute_ms) = measure(
            &gpu,
            &scene,
            &spec(brute, of_size[0].1.clone()),
            args.frames,
            &label,
        )?;
        let brute_ms = brute_ms.whole_ms;
        for (profile, params) in of_size {
            let run = |variant: &'static Variant| {
                let label = format!("{w}x{h} {} ({profile})", variant.name);
                let (image, timing) = measure(
                    &gpu,
                    &scene,
                    &spec(variant, params.clone()),
                    args.frames,
                    &label,
                )?;
                let error = compare(&image, &reference)
                    .ok_or("the outdoor image and the brute force differ in size")?;
                Ok::<_, String>((timing, error))
            };
            let (trees_timing, error) = run(trees)?;
            let (no_trees_timing, no_trees_error) = run(no_trees)?;
            rows.push(OutdoorRow {
                size: *size,
                profile: profile.clone(),
                trees: trees_timing,
                no_trees: no_trees_timing,
                brute_ms,
                psnr_db: error.psnr_db,
                p99: error.p99,
                psnr_no_trees_db: no_trees_error.psnr_db,
            });
        }
    }
    let accuracy = run_sweep(&gpu, &sweep)?;
    let csv_path = args.out.join("outdoor.csv");
    write_file(&csv_path, to_csv(&rows, args.frames))?;
    let chart = args.out.join("outdoor_speed_accuracy.png");
    write_outdoor_chart(&rows, &chart)?;
    out.text(table(&rows));
    let accuracy_path = args.out.join("accuracy.csv");
    if !accuracy.is_empty() {
        write_file(&accuracy_path, accuracy_csv(&accuracy))?;
        out.text(accuracy_table(&accuracy));
    }
    let accuracy_written = match accuracy.is_empty() {
        true => String::new(),
        false => format!(", {}", accuracy_path.display()),
    };
    out.line(format_args!(
        "wrote {}{accuracy_written} and {}",
        csv_path.display(),
        chart.display()
    ));
    Ok(())
}

/// Each size with its profiles and their parameters, in `--sizes` order.
type SizePlans = [([u32; 2], Vec<(String, ParamSet)>)];

/// The sizes `--accuracy-sizes` names, each with its first profile and parameters; `none`
/// alone names no size.
fn sweep_sizes(
    args: &BenchOutdoorArgs,
    plans: &SizePlans,
) -> Result<Vec<([u32; 2], String, ParamSet)>, String> {
    if args.accuracy_sizes.iter().all(|s| s == "none") {
        return Ok(Vec::new());
    }
    let mut sizes = Vec::new();
    for text in &args.accuracy_sizes {
        let size = screen_size(text).map_err(|e| format!("--accuracy-sizes: {e}"))?;
        let (_, of_size) = plans
            .iter()
            .find(|(s, _)| *s == size)
            .ok_or_else(|| format!("--accuracy-sizes: {text} is not one of --sizes"))?;
        let (profile, params) = &of_size[0];
        sizes.push((size, profile.clone(), params.clone()));
    }
    Ok(sizes)
}

fn spec(variant: &'static Variant, params: ParamSet) -> FrameSpec {
    FrameSpec {
        variant,
        params,
        ..FrameSpec::new(Path::new("."), variant)
    }
}

/// Runs a warm-up frame and `frames` timed ones, each pass alone; returns the last radiance
/// and the outdoor passes' medians (for the brute force, its `whole_ms` alone is set). The
/// run's wall time goes to stderr under `label`.
fn measure(
    gpu: &Gpu,
    scene: &Scene,
    spec: &FrameSpec,
    frames: usize,
    label: &str,
) -> Result<(Readback, Timing), String> {
    let started = Instant::now();
    let mut driver = FrameDriver::new(gpu, scene, spec).map_err(|e| format!("{label}: {e}"))?;
    driver
        .run_frames_isolated(1, |_| {})
        .map_err(|e| format!("{label}: {e}"))?;
    let stats = driver
        .run_frames_isolated(frames, |_| {})
        .map_err(|e| format!("{label}: {e}"))?;
    check_frame(&driver).map_err(|e| format!("{label}: {e}"))?;
    let prefix = match spec.variant.brute_force {
        true => "outdoor_brute/",
        false => "outdoor/",
    };
    let mut timing = Timing::default();
    let mut timed = 0;
    for pass in pass_medians(&stats) {
        let (true, Some(ms)) = (pass.name.starts_with(prefix), pass.wall_ms) else {
            continue;
        };
        timed += 1;
        timing.whole_ms += ms;
        match stage_of(driver.plan(), &pass.name) {
            "ray march" => timing.march_ms += ms,
            "min/max trees" => timing.build_ms += ms,
            _ => {}
        }
    }
    let no_march = !spec.variant.brute_force && timing.march_ms <= 0.0;
    if timed == 0 || no_march {
        return Err(format!(
            "{label}: no `{prefix}` pass ran (are the shafts off? `shafts` must be 1)"
        ));
    }
    let image = driver.radiance().map_err(|e| format!("{label}: {e}"))?;
    eprintln!(
        "{label}: {:.1} s for {} frames",
        started.elapsed().as_secs_f64(),
        frames + 1
    );
    Ok((image, timing))
}

/// The CSV's header.
pub const CSV_HEADER: &str = "width,height,profile,frames,clock,march_ms,build_ms,whole_ms,\
march_no_trees_ms,build_no_trees_ms,whole_no_trees_ms,brute_ms,speedup_vs_brute,\
trees_march_speedup,trees_march_build_speedup,trees_whole_speedup,psnr_db,p99,psnr_no_trees_db,\
published_gpu,published_ms,published_brute_ms,published_speedup_vs_brute,\
published_trees_march_speedup,published_trees_march_build_speedup,published_trees_whole_speedup";

fn to_csv(rows: &[OutdoorRow], frames: usize) -> String {
    let mut csv = format!("{CSV_HEADER}\n");
    for r in rows {
        let [t, n] = [&r.trees, &r.no_trees];
        let s = r.tree_speedups();
        let _ = write!(
            csv,
            "{},{},{},{frames},{CLOCK_COLUMN},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},\
             {:.3},{:.3},{:.3},{:.3},{:.2},{:.6},{:.2},",
            r.size[0],
            r.size[1],
            r.profile,
            t.march_ms,
            t.build_ms,
            t.whole_ms,
            n.march_ms,
            n.build_ms,
            n.whole_ms,
            r.brute_ms,
            r.speedup_vs_brute(),
            s[0],
            s[1],
            s[2],
            r.psnr_db,
            r.p99,
            r.psnr_no_trees_db
        );
        match chapter(&r.profile) {
            Some(c) => {
                let trees = c
                    .trees
                    .map_or(",,".to_owned(), |[a, b, w]| format!("{a},{b},{w}"));
                let _ = writeln!(
                    csv,
                    "{},{},{},{:.2},{trees}",
                    c.gpu, c.ms, c.brute_ms, c.speedup
                );
            }
            None => csv.push_str(",,,,,,\n"),
        }
    }
    csv
}

/// The console table's heads and widths (the first two left-aligned).
const TABLE_HEAD: &str = "size,profile,march,march_nt,build,build_nt,whole,whole_nt,brute,\
x brute (ch.),x march (ch.),x +build (ch.),x whole (ch.),PSNR,p99,PSNR_nt,ch. ms (GPU)";
const WIDTHS: [usize; 17] = [10, 28, 9, 9, 8, 8, 9, 9, 10, 15, 13, 14, 13, 6, 8, 7, 21];

/// The console's table: the CSV's figures, the chapter's in brackets beside ours.
fn table(rows: &[OutdoorRow]) -> String {
    let mut t = String::new();
    let mut line = |cells: Vec<String>| {
        for (k, (cell, w)) in cells.iter().zip(WIDTHS).enumerate() {
            let _ = match k {
                0 | 1 => write!(t, "{cell:<w$} "),
                _ => write!(t, "{cell:>w$} "),
            };
        }
        t.truncate(t.trim_end().len());
        t.push('\n');
    };
    line(TABLE_HEAD.split(',').map(str::to_owned).collect());
    let ratio = |ours: f64, theirs: Option<f64>| match theirs {
        Some(c) => format!("{ours:.2} ({c})"),
        None => format!("{ours:.2} (-)"),
    };
    for r in rows {
        let ch = chapter(&r.profile);
        let s = r.tree_speedups();
        let tree = |k: usize| ch.and_then(|c| c.trees).map(|t| t[k]);
        let ms = |v: f64| format!("{v:.3}");
        line(vec![
            format!("{}x{}", r.size[0], r.size[1]),
            r.profile.clone(),
            ms(r.trees.march_ms),
            ms(r.no_trees.march_ms),
            ms(r.trees.build_ms),
            ms(r.no_trees.build_ms),
            ms(r.trees.whole_ms),
            ms(r.no_trees.whole_ms),
            format!("{:.2}", r.brute_ms),
            ratio(
                r.speedup_vs_brute(),
                ch.map(|c| (c.speedup * 10.0).round() / 10.0),
            ),
            ratio(s[0], tree(0)),
            ratio(s[1], tree(1)),
            ratio(s[2], tree(2)),
            format!("{:.2}", r.psnr_db),
            format!("{:.5}", r.p99),
            format!("{:.2}", r.psnr_no_trees_db),
            ch.map_or("-".to_owned(), |c| format!("{} ({})", c.ms, c.gpu)),
        ]);
    }
    let _ = writeln!(
        t,
        "ms: medians of the {CLOCK}; march/build/whole: the \"ray march\" stage, the \
         \"min/max trees\" stage (without trees: the slice origins per cascade alone), every \
         outdoor/ pass; _nt: epipolar_no_trees; brute: every outdoor_brute/ pass; x march = \
         march_nt / march, x +build = (march_nt + build_nt) / (march + build), x whole = \
         whole_nt / whole, x brute = brute / whole; PSNR and p99 (tone-mapped) against the \
         brute force; (ch.): the chapter's figure (GTX 680 rows alone for the trees' speed-ups)"
    );
    t
}
