//! `epigraph bench --suite`: runs every run of a suite that is not stored yet (all of them
//! without `--resume`), storing each row and its images as it finishes, then the stability
//! cases, and builds results.csv, results.json, the charts and report.html from every stored
//! row.

use super::bench::{bench_env, measure_row, open_for, progress, BenchArgs, Truths};
use super::bench_charts::{ensure_font, speed_accuracy_chart};
use super::bench_html::{report, Chart, ReportInput};
use super::bench_images::{error_map, save_error_map, save_radiance, thumbnail};
use super::bench_lights::{print_lights_table, scene_tag};
use super::bench_lights_chart::write_light_charts;
use super::bench_report::{csv_with_env, fill_ratios, json, print_table, BenchEnv, BenchRow};
use super::bench_resume::RunStore;
use super::bench_stability::{run_stability, settings_text, CaseLine};
use super::bench_suite::{load_suite, Suite};
use super::bench_suite_runs::SuiteRun;
use super::console::Out;
use super::output::{check_dir, write_atomically, write_file};
use std::time::Instant;

/// Runs the suite `--suite` names into `--out` (default `out/bench/NAME`).
pub fn run(args: &BenchArgs, out: &mut Out) -> Result<(), String> {
    let started = Instant::now();
    let name = args.suite.as_deref().unwrap_or_default();
    let dir = args.out_dir();
    check_dir("--out", &dir)?;
    // The charts' font, before a long bench rather than after it.
    ensure_font()?;
    let suite = load_suite(name, &args.scene_dir, &args.profiles_file)?;
    let runs = suite.runs(&args.profiles_file)?;
    let Some(first) = runs.first() else {
        return Err(format!("{}: the suite has no runs", suite.file.display()));
    };
    let store = RunStore::open(&dir, args.resume)?;
    let first_args = run_args(args, &suite, first);
    let scene = &suite.scenes[first.scene].1;
    let gpu = open_for(&first_args, scene, &first.profile, first.variant)?;
    let env = bench_env(&gpu, suite.clock)?;
    let todo: Vec<&SuiteRun> = runs
        .iter()
        .filter(|r| {
            let settings = settings(&run_args(args, &suite, r), &env);
            store.load_row(&r.id, &settings).is_none()
        })
        .collect();
    let stability_settings = suite
        .stability
        .as_ref()
        .map(|s| settings_text(s, &args.profiles_file));
    let stored_stability = stability_settings
        .as_deref()
        .and_then(|s| store.load::<Vec<CaseLine>>("stability", s));
    let stability_count = match (&suite.stability, &stored_stability) {
        (Some(s), None) => s.variants.len() * s.cases.len(),
        _ => 0,
    };
    let bar = progress((todo.len() + stability_count) as u64);
    let mut truths = Truths::default();
    for run in &todo {
        bar.set_message(run.id.clone());
        measure_and_store(args, &suite, run, &gpu, &env, &store, &mut truths)?;
        bar.suspend(|| out.line(format_args!("ran {}", run.id)));
        bar.inc(1);
    }
    let stability = match (&suite.stability, stored_stability) {
        (Some(_), Some(lines)) => lines,
        (Some(spec), None) => {
            let lines = run_stability(&gpu, spec, &args.profiles_file, |label| {
                bar.set_message(format!("stability {label}"));
                bar.inc(1);
            })?;
            store.save(
                "stability",
                stability_settings.as_deref().unwrap_or(""),
                &lines,
            )?;
            lines
        }
        (None, _) => Vec::new(),
    };
    bar.finish_and_clear();
    let mut rows = Vec::with_capacity(runs.len());
    for run in &runs {
        let settings = settings(&run_args(args, &suite, run), &env);
        let row = store
            .load_row(&run.id, &settings)
            .ok_or_else(|| format!("{}: the stored row cannot be read back", run.id))?;
        rows.push(row);
    }
    fill_ratios(&mut rows)?;
    out.line(format_args!(
        "ran {} of {} runs ({} kept from {}){}",
        todo.len(),
        runs.len(),
        runs.len() - todo.len(),
        store.file("").display(),
        match stability_count {
            0 if suite.stability.is_some() => ", stability cases kept",
            _ => "",
        }
    ));
    let charts = write_charts(&suite, &rows, &dir)?;
    let light_charts = match suite.light_counts.is_empty() {
        true => Vec::new(),
        false => write_light_charts(&rows, suite.clock, &dir)?,
    };
    let html = report(&ReportInput {
        suite: &suite,
        runs: &runs,
        rows: &rows,
        env: &env,
        charts: &charts,
        light_charts: &light_charts,
        stability: &stability,
        store: &store,
        seconds: started.elapsed().as_secs_f64(),
    })?;
    write_file(&dir.join("results.csv"), csv_with_env(&rows, &env))?;
    let mut doc = json(&rows, &env);
    doc["suite"] = suite.name.clone().into();
    doc["stability"] = serde_json::to_value(&stability).map_err(|e| e.to_string())?;
    let text = serde_json::to_string_pretty(&doc).map_err(|e| e.to_string())?;
    write_file(&dir.join("results.json"), text)?;
    write_file(&dir.join("report.html"), html)?;
    print_table(&rows, &env, out);
    if !suite.light_counts.is_empty() {
        print_lights_table(&rows, &env, out);
    }
    out.line(format_args!(
        "wrote {} (report.html, results.csv, results.json, runs/)",
        dir.display()
    ));
    let failed = stability.iter().filter(|l| !l.pass).count();
    match failed {
        0 => Ok(()),
        n => Err(format!(
            "{n} stability cases fail their bounds (see {})",
            dir.join("report.html").display()
        )),
    }
}

/// `bench`'s arguments for one run: the suite's size, frames, clock, ground truth and
/// overrides (then the command line's `--set`, then the scene path).
fn run_args(args: &BenchArgs, suite: &Suite, run: &SuiteRun) -> BenchArgs {
    let group = &suite.groups[run.group];
    let mut set = suite.set.clone();
    set.extend(args.set.iter().cloned());
    set.push(run.path.set().to_owned());
    BenchArgs {
        size: format!("{}x{}", group.size[0], group.size[1]),
        frames: group.frames,
        warmup: group.warmup,
        clock: suite.clock,
        truth_shadow: group.truth_shadow,
        truth_substeps: group.truth_substeps,
        set,
        ..args.clone()
    }
}

/// Everything a stored row depends on besides its run's name: a resumed bench reruns the
/// rows made under other settings or on another adapter.
fn settings(args: &BenchArgs, env: &BenchEnv) -> String {
    format!(
        "frames={} warmup={} truth={}x{} set={:?} graph={} shaders={} profiles={} limits={:?} \
         adapter={} driver={} clock={} binding={}",
        args.frames,
        args.warmup,
        args.truth_shadow,
        args.truth_substeps,
        args.set,
        args.graph.display(),
        args.shaders.display(),
        args.profiles_file.display(),
        args.limits,
        env.adapter,
        env.driver,
        env.clock.name(),
        env.uniform_binding
    )
}

/// Measures one run, writes its image, its error map and the truth's image, then its row.
fn measure_and_store(
    args: &BenchArgs,
    suite: &Suite,
    run: &SuiteRun,
    gpu: &epigraph_resources::Gpu,
    env: &BenchEnv,
    store: &RunStore,
    truths: &mut Truths,
) -> Result<(), String> {
    let run_args = run_args(args, suite, run);
    let (name, scene) = &suite.scenes[run.scene];
    let (row, measured) = measure_row(
        &run_args,
        gpu,
        (name, scene),
        &run.profile,
        run.variant,
        truths,
    )?;
    let truth = truths.get(&run_args, gpu, (name, scene), run.variant.reference())?;
    let map = error_map(&measured.radiance, truth)
        .ok_or_else(|| format!("{}: the ground truth has another size", run.id))?;
    save_radiance(&thumbnail(truth), &store.file(&truth_image(run, suite)))?;
    save_radiance(
        &thumbnail(&measured.radiance),
        &store.file(&format!("{}.png", run.id)),
    )?;
    save_error_map(&map, &store.file(&format!("{}.error.png", run.id)))?;
    store.save_row(&run.id, &settings(&run_args, env), &row)
}

/// The file name of the ground truth's thumbnail that `run` is measured against.
pub fn truth_image(run: &SuiteRun, suite: &Suite) -> String {
    let [w, h] = suite.groups[run.group].size;
    let (name, scene) = &suite.scenes[run.scene];
    let scene = scene_tag(name, scene, !suite.light_counts.is_empty());
    format!("truth-{w}x{h}-{scene}-{}.png", run.variant.reference().name)
}

/// One speed-against-accuracy chart per size and scene path, written beside the report.
fn write_charts(
    suite: &Suite,
    rows: &[BenchRow],
    dir: &std::path::Path,
) -> Result<Vec<Chart>, String> {
    let mut charts = Vec::new();
    for group in &suite.groups {
        let [w, h] = group.size;
        for path in &group.paths {
            let of: Vec<BenchRow> = rows
                .iter()
                .filter(|r| (r.width, r.height) == (w, h) && r.scene_path == path.name())
                .cloned()
                .collect();
            let file = dir.join(format!("speed_accuracy_{w}x{h}_{}.png", path.name()));
            write_atomically(&file, |tmp| speed_accuracy_chart(&of, suite.clock, tmp))?;
            charts.push(Chart {
                title: format!("{w}x{h}, {} scene passes", path.name()),
                file,
            });
        }
    }
    Ok(charts)
}
