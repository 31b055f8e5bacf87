//! Bench rows, their CSV and JSON files and the table printed after a bench.

use super::bench_measure::{Clock, MemoryFigures, StageTime};
use super::console::Out;
use super::output::write_file;
use epigraph_frame::timing::PassMedian;
use epigraph_frame::{ErrorMetrics, Variant};
use std::fmt::Write;
use std::path::Path;

/// Where a bench ran: the same for every row of one report.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BenchEnv {
    /// The adapter as `epigraph_resources::gpu::describe` writes it.
    pub adapter: String,
    /// The driver and its version text.
    pub driver: String,
    /// Where stage and pass times come from.
    pub clock: Clock,
    /// How the executor binds uniform blocks (`UniformBinding::name`).
    pub uniform_binding: String,
}

/// One scene x variant x profile.
#[derive(Debug, Clone)]
pub struct BenchRow {
    /// Scene name.
    pub scene: String,
    /// Variant name.
    pub variant: String,
    /// Profile name.
    pub profile: String,
    /// How many lights the scene was run with: its first `lights` (all of them without
    /// `--light-counts`).
    pub lights: usize,
    /// Screen width.
    pub width: u32,
    /// Screen height.
    pub height: u32,
    /// Timed frames.
    pub frames: usize,
    /// Median GPU time per frame (sum of passes), `None` without timestamps.
    pub frame_ms: Option<f64>,
    /// `frame_ms` over the brute-force reference's, same scene and profile, same run.
    pub time_vs_brute_force: Option<f64>,
    /// Median wall clock per frame, submit to completion (under `--clock isolated`, the sum
    /// of the passes run one at a time).
    pub wall_ms: f64,
    /// `wall_ms` over the reference's.
    pub wall_vs_brute_force: f64,
    /// Median time of the scattering stages alone (what the variants differ in), under the
    /// clock.
    pub scatter_ms: Option<f64>,
    /// `scatter_ms` over the reference's.
    pub scatter_vs_brute_force: Option<f64>,
    /// Error of the linear radiance against the scene's ground truth (the brute force with
    /// a `truth_shadow`-sized shadow map and `truth_substeps` steps a texel at the same size),
    /// one image for every row.
    pub error: ErrorMetrics,
    /// Shadow-map size of the ground truth.
    pub truth_shadow: u32,
    /// March steps per shadow-map texel of the ground truth.
    pub truth_substeps: u32,
    /// Bytes the executor allocated.
    pub bytes: u64,
    /// The plan's memory figures.
    pub memory: MemoryFigures,
    /// How the scene passes drew the scene: `raster` (meshes) or `raycast`.
    pub scene_path: String,
    /// Median times per stage.
    pub stages: Vec<StageTime>,
    /// Median times per pass.
    pub passes: Vec<PassMedian>,
}

/// Sets every row's ratios to brute force from its reference's row: the brute force of the
/// same colouring at the same scene, light count, profile, size and scene path.
pub fn fill_ratios(rows: &mut [BenchRow]) -> Result<(), String> {
    let ratio = |a: Option<f64>, b: Option<f64>| Some(a? / b?);
    let mut ratios = Vec::with_capacity(rows.len());
    for r in rows.iter() {
        let variant = Variant::by_name(&r.variant).map_err(|e| e.to_string())?;
        let name = variant.reference().name;
        let reference = rows
            .iter()
            .find(|b| {
                b.variant == name
                    && (&b.scene, &b.profile, &b.scene_path)
                        == (&r.scene, &r.profile, &r.scene_path)
                    && (b.lights, b.width, b.height) == (r.lights, r.width, r.height)
            })
            .ok_or_else(|| {
                format!(
                    "{} ({} lights) {}: no {name} reference was rendered",
                    r.scene, r.lights, r.profile
                )
            })?;
        ratios.push((
            ratio(r.frame_ms, reference.frame_ms),
            r.wall_ms / reference.wall_ms,
            ratio(r.scatter_ms, reference.scatter_ms),
        ));
    }
    for (r, (time, wall, scatter)) in rows.iter_mut().zip(ratios) {
        r.time_vs_brute_force = time;
        r.wall_vs_brute_force = wall;
        r.scatter_vs_brute_force = scatter;
    }
    Ok(())
}

/// The CSV header; one line per row follows.
pub const CSV_HEADER: &str = "scene,variant,profile,lights,width,height,frames,frame_ms,time_vs_brute_force,scatter_ms,scatter_vs_brute_force,rmse,psnr_db,p99,frac_over,bytes,wall_ms,wall_vs_brute_force,truth_shadow,truth_substeps";

fn opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| format!("{x}"))
}

/// The CSV text: [`CSV_HEADER`] then one line per row (`inf` PSNR for identical images,
/// empty times without timestamps).
pub fn csv(rows: &[BenchRow]) -> String {
    let mut out = format!("{CSV_HEADER}\n");
    for r in rows {
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.scene,
            r.variant,
            r.profile,
            r.lights,
            r.width,
            r.height,
            r.frames,
            opt(r.frame_ms),
            opt(r.time_vs_brute_force),
            opt(r.scatter_ms),
            opt(r.scatter_vs_brute_force),
            r.error.rmse,
            r.error.psnr_db,
            r.error.p99,
            r.error.frac_over,
            r.bytes,
            r.wall_ms,
            r.wall_vs_brute_force,
            r.truth_shadow,
            r.truth_substeps
        );
    }
    out
}

/// Writes [`csv`] to `path`.
pub fn write_csv(rows: &[BenchRow], path: &Path) -> Result<(), String> {
    write_file(path, csv(rows))
}

/// [`csv`] with four more columns: `scene_path`, then the environment's `uniform_binding`,
/// `adapter` (quoted: it holds commas) and `clock` on every row.
pub fn csv_with_env(rows: &[BenchRow], env: &BenchEnv) -> String {
    let plain = csv(rows);
    let mut lines = plain.lines();
    let header = lines.next().unwrap_or(CSV_HEADER);
    let mut out = format!("{header},scene_path,uniform_binding,adapter,clock\n");
    let adapter = format!("\"{}\"", env.adapter.replace('"', "\"\""));
    for (line, row) in lines.zip(rows) {
        let _ = writeln!(
            out,
            "{line},{},{},{adapter},{}",
            row.scene_path,
            env.uniform_binding,
            env.clock.name()
        );
    }
    out
}

/// The JSON document: the adapter, the clock, the uniform binding and every row with its
/// stages and passes (`psnr_db` is null for identical images).
pub fn json(rows: &[BenchRow], env: &BenchEnv) -> serde_json::Value {
    let rows: Vec<serde_json::Value> = rows.iter().map(row_json).collect();
    serde_json::json!({
        "adapter": env.adapter,
        "driver": env.driver,
        "clock": env.clock.name(),
        "uniform_binding": env.uniform_binding,
        "results": rows,
    })
}

/// One row of [`json`]'s `results`.
pub fn row_json(r: &BenchRow) -> serde_json::Value {
    serde_json::json!({
        "scene": r.scene,
        "variant": r.variant,
        "profile": r.profile,
        "lights": r.lights,
        "width": r.width,
        "height": r.height,
        "frames": r.frames,
        "frame_ms": r.frame_ms,
        "time_vs_brute_force": r.time_vs_brute_force,
        "wall_ms": r.wall_ms,
        "wall_vs_brute_force": r.wall_vs_brute_force,
        "scatter_ms": r.scatter_ms,
        "scatter_vs_brute_force": r.scatter_vs_brute_force,
        "rmse": r.error.rmse,
        "psnr_db": r.error.psnr_db.is_finite().then_some(r.error.psnr_db),
        "p99": r.error.p99,
        "frac_over": r.error.frac_over,
        "bytes": r.bytes,
        "truth_shadow": r.truth_shadow,
        "truth_substeps": r.truth_substeps,
        "stages": r.stages,
        "memory": r.memory,
        "scene_path": r.scene_path,
        "passes": r.passes.iter().map(|p| serde_json::json!({
            "name": p.name, "gpu_ms": p.gpu_ms, "cpu_record_us": p.cpu_record_us,
            "wall_ms": p.wall_ms,
        })).collect::<Vec<_>>(),
    })
}

/// Writes [`json`] to `path`.
pub fn write_json(rows: &[BenchRow], env: &BenchEnv, path: &Path) -> Result<(), String> {
    let text = serde_json::to_string_pretty(&json(rows, env)).map_err(|e| e.to_string())?;
    write_file(path, text)
}

/// Prints one line per row: timestamp and wall-clock frame times and their ratios to brute
/// force, the scattering time under the clock, and the error.
pub fn print_table(rows: &[BenchRow], env: &BenchEnv, out: &mut Out) {
    out.line(format_args!(
        "bench on {} ({} clock), uniforms bound as {}: {} runs",
        env.adapter,
        env.clock.name(),
        env.uniform_binding,
        rows.len()
    ));
    let ms = |v: Option<f64>| v.map_or("-".into(), |ms| format!("{ms:.2}"));
    let times = |v: Option<f64>| v.map_or("-".into(), |r| format!("{r:.3}"));
    for row in rows {
        out.line(format_args!(
            "{:<16} lights {:<2} {:<28} {:<16} {:>9} ms  x{:<6} wall {:>9} ms  x{:<6} scattering {:>9} ms  x{:<6} rmse {:.3e}  psnr {:>6.2} dB",
            row.scene,
            row.lights,
            row.variant,
            row.profile,
            ms(row.frame_ms),
            times(row.time_vs_brute_force),
            ms(Some(row.wall_ms)),
            times(Some(row.wall_vs_brute_force)),
            ms(row.scatter_ms),
            times(row.scatter_vs_brute_force),
            row.error.rmse,
            row.error.psnr_db
        ));
    }
}
