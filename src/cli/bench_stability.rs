//! The stability cases a suite runs (crates/frame/src/stability): each case swept at a small
//! size for each variant against brute force, held to the variant's bounds at the profile,
//! and summarised as one line per variant and case.

use super::bench_suite::StabilitySpec;
use super::frame_setup::param_set;
use super::graph_args::ParamArgs;
use epigraph_frame::stability::bounds::for_variant;
use epigraph_frame::stability::{run_case, Row, Settings};
use epigraph_resources::Gpu;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// One case of one variant over its sweep positions.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CaseLine {
    /// Variant held against brute force.
    pub variant: String,
    /// Case name.
    pub case: String,
    /// Item of docs/technique.md section 7.
    pub item: u32,
    /// Scene file stem.
    pub scene: String,
    /// Sweep positions run.
    pub positions: usize,
    /// Largest inscattering error over the brute force's peak, at a position.
    pub max_error: f64,
    /// The same after the small move.
    pub max_moved_error: f64,
    /// The bound of both.
    pub error_bound: f64,
    /// Largest frame-to-frame change over the brute force's.
    pub max_temporal: f64,
    /// Its bound.
    pub temporal_bound: f64,
    /// NaN, infinite or unfilled pixels over every frame.
    pub broken_pixels: usize,
    /// Every position within its bounds.
    pub pass: bool,
}

/// What the stored lines were made under: a resumed bench reruns the cases otherwise.
pub fn settings_text(spec: &StabilitySpec, profiles_file: &Path) -> String {
    let variants: Vec<&str> = spec.variants.iter().map(|v| v.name).collect();
    let cases: Vec<&str> = spec.cases.iter().map(|c| c.name).collect();
    format!(
        "stability {}x{} positions={} profile={} ({}) variants={variants:?} cases={cases:?}",
        spec.size[0],
        spec.size[1],
        spec.positions,
        spec.profile,
        profiles_file.display()
    )
}

/// Sweeps every case for every variant; `each` is called with `variant case` as each starts.
pub fn run_stability(
    gpu: &Gpu,
    spec: &StabilitySpec,
    profiles_file: &Path,
    mut each: impl FnMut(&str),
) -> Result<Vec<CaseLine>, String> {
    let [w, h] = spec.size;
    let params = param_set(&ParamArgs {
        profile: Some(spec.profile.clone()),
        profiles: profiles_file.to_path_buf(),
        size: Some(format!("{w}x{h}")),
        set: Vec::new(),
    })?;
    let mut lines = Vec::new();
    for &variant in &spec.variants {
        let settings = Settings {
            root: PathBuf::from("."),
            variant,
            params: params.clone(),
            size: spec.size,
            positions: spec.positions,
            bounds: for_variant(variant, &spec.profile),
        };
        for case in &spec.cases {
            each(&format!("{} {}", variant.name, case.name));
            let run = run_case(gpu, case, &settings)
                .map_err(|e| format!("stability {} {}: {e}", variant.name, case.name))?;
            lines.push(summarise(variant.name, &run.rows));
        }
    }
    Ok(lines)
}

/// The line of one case's rows (at least one).
fn summarise(variant: &str, rows: &[Row]) -> CaseLine {
    let max = |f: fn(&Row) -> f64| rows.iter().map(f).fold(0.0, f64::max);
    let first = &rows[0];
    CaseLine {
        variant: variant.to_owned(),
        case: first.case.to_owned(),
        item: first.item,
        scene: first.scene.to_owned(),
        positions: rows.len(),
        max_error: max(|r| r.figures.error),
        max_moved_error: max(|r| r.moved.error),
        error_bound: first.bounds.error,
        max_temporal: max(|r| r.temporal),
        temporal_bound: first.bounds.temporal,
        broken_pixels: rows.iter().map(|r| r.non_finite() + r.unfilled()).sum(),
        pass: rows.iter().all(Row::pass),
    }
}
