//! What `render` and `bench` share: parameter sets from a profile, a size and overrides, a
//! scene loaded with positioned errors, the adapter opened for a plan, and the table printed
//! after a render.

use super::graph_args::ParamArgs;
use epigraph_frame::timing::PassMedian;
use epigraph_graph::plan::Plan;
use epigraph_graph::ParamSet;
use epigraph_scene::Scene;
use std::fmt::Write;
use std::path::Path;

/// The screen when neither `--size` nor the profile gives one: small enough for lavapipe.
pub const MODEST_SIZE: [u32; 2] = [640, 360];

/// Profile, then `--size`, then `--set`; [`MODEST_SIZE`] where none of them sets the screen.
pub fn param_set(args: &ParamArgs) -> Result<ParamSet, String> {
    let params = args.params().map_err(|e| e.to_string())?;
    Ok(match (params.get("screen.w"), params.get("screen.h")) {
        (Some(_), Some(_)) => params,
        _ => params
            .with("screen.w", f64::from(MODEST_SIZE[0]))
            .with("screen.h", f64::from(MODEST_SIZE[1])),
    })
}

/// Reads a scene file, or a glTF file (`.gltf`, `.glb`) as a scene with default medium,
/// shadow and ambient; the error lists every problem at `file:line:column`. The scene's
/// notes (ignored glTF extensions, the glTF light used) go to stderr, one line each.
pub fn load_scene(path: &Path) -> Result<Scene, String> {
    let scene = epigraph_scene::load(path).map_err(|e| e.to_string())?;
    for note in &scene.notes {
        eprintln!("{note}");
    }
    Ok(scene)
}

/// Mebibytes with two decimals.
pub fn mib(bytes: u64) -> String {
    format!("{:.2}", bytes as f64 / (1024.0 * 1024.0))
}

/// The closing table: per pass median GPU ms, CPU record µs and live MiB, then the totals.
pub fn timing_table(plan: &Plan, passes: &[PassMedian], frames: usize) -> String {
    let width = passes
        .iter()
        .map(|p| p.name.len())
        .max()
        .unwrap_or(4)
        .max(5);
    let live = plan.live_bytes_per_pass();
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{:<width$}  {:>10}  {:>10}  {:>9}",
        "pass", "gpu ms", "cpu us", "live MiB"
    );
    for (i, p) in passes.iter().enumerate() {
        let gpu = p.gpu_ms.map_or("-".to_owned(), |ms| format!("{ms:.3}"));
        let bytes = live.get(i).copied().unwrap_or(0);
        let _ = writeln!(
            out,
            "{:<width$}  {gpu:>10}  {:>10.1}  {:>9}",
            p.name,
            p.cpu_record_us,
            mib(bytes)
        );
    }
    let total: Option<f64> = passes.iter().map(|p| p.gpu_ms).sum();
    let total = total.map_or("-".to_owned(), |ms| format!("{ms:.3}"));
    let _ = writeln!(
        out,
        "{:<width$}  {total:>10}  (medians over {frames} frames)",
        "frame"
    );
    let m = &plan.memory;
    let _ = writeln!(
        out,
        "memory: requested {} MiB, allocated {} MiB, peak live {} MiB, imported {} MiB",
        mib(m.requested_bytes),
        mib(m.allocated_bytes),
        mib(m.peak_live_bytes),
        mib(m.imported_bytes)
    );
    out
}

/// How an executor on `gpu` binds uniform blocks, as every timing line says it
/// (`uniforms as storage-copied`); an unknown `EPIGRAPH_UNIFORM_BINDING` is named.
pub fn binding_mode(gpu: &epigraph_resources::Gpu) -> String {
    match epigraph_resources::UniformBinding::for_adapter(&gpu.info) {
        Ok(mode) => format!("uniforms as {mode}"),
        Err(e) => e,
    }
}
