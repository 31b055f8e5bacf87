//! The finished runs of a suite under `OUT/runs/`: one JSON file per run (the row as
//! results.json writes it, with the settings it was made under), written atomically so an
//! interrupted bench leaves whole rows or none, and the run's images beside it. `--resume`
//! keeps the rows made under the same settings; without it the folder starts empty.

use super::bench_measure::{MemoryFigures, StageTime};
use super::bench_report::{row_json, BenchRow};
use super::output::{check_dir, write_file};
use epigraph_frame::timing::PassMedian;
use epigraph_frame::ErrorMetrics;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The `runs/` folder of a suite's output.
pub struct RunStore {
    dir: PathBuf,
}

/// One stored value and the settings it was made under.
#[derive(Serialize, Deserialize)]
struct Stored<T> {
    settings: String,
    value: T,
}

/// A row as [`row_json`] writes it; the ratios are left out, since they are taken again
/// from the reference's row. A row stored before rows had a light count is run again.
#[derive(Deserialize)]
struct RowFile {
    scene: String,
    variant: String,
    profile: String,
    lights: Option<usize>,
    width: u32,
    height: u32,
    frames: usize,
    frame_ms: Option<f64>,
    wall_ms: f64,
    scatter_ms: Option<f64>,
    rmse: f64,
    psnr_db: Option<f64>,
    p99: f64,
    frac_over: f64,
    bytes: u64,
    truth_shadow: u32,
    truth_substeps: u32,
    stages: Vec<StageTime>,
    memory: MemoryFigures,
    scene_path: String,
    passes: Vec<PassFile>,
}

#[derive(Deserialize)]
struct PassFile {
    name: String,
    gpu_ms: Option<f64>,
    cpu_record_us: f64,
    wall_ms: Option<f64>,
}

impl RunStore {
    /// `out/runs`, made if missing; emptied of rows and images unless `resume`.
    pub fn open(out: &Path, resume: bool) -> Result<RunStore, String> {
        let dir = out.join("runs");
        check_dir("--out", &dir)?;
        if !resume {
            let entries = std::fs::read_dir(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
            for path in entries.filter_map(|e| e.ok()).map(|e| e.path()) {
                let ours = path.extension().is_some_and(|x| x == "json" || x == "png");
                if ours && path.is_file() {
                    std::fs::remove_file(&path)
                        .map_err(|e| format!("{}: cannot remove: {e}", path.display()))?;
                }
            }
        }
        Ok(RunStore { dir })
    }

    /// The file `NAME` in the folder (`ID.json`, `ID.png`, `ID.error.png`).
    pub fn file(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    /// The value stored as `NAME.json` under the same `settings`, if any.
    pub fn load<T: DeserializeOwned>(&self, name: &str, settings: &str) -> Option<T> {
        let text = std::fs::read_to_string(self.file(&format!("{name}.json"))).ok()?;
        let stored: Stored<T> = serde_json::from_str(&text).ok()?;
        (stored.settings == settings).then_some(stored.value)
    }

    /// Stores `value` as `NAME.json` with its `settings`.
    pub fn save<T: Serialize>(&self, name: &str, settings: &str, value: T) -> Result<(), String> {
        let stored = Stored {
            settings: settings.to_owned(),
            value,
        };
        let text = serde_json::to_string_pretty(&stored).map_err(|e| e.to_string())?;
        write_file(&self.file(&format!("{name}.json")), text)
    }

    /// The row of run `id` made under `settings`, where it and its images are all there.
    pub fn load_row(&self, id: &str, settings: &str) -> Option<BenchRow> {
        let images = [".png", ".error.png"].map(|ext| self.file(&format!("{id}{ext}")));
        if !images.iter().all(|p| p.is_file()) {
            return None;
        }
        let row: RowFile = self.load(id, settings)?;
        Some(BenchRow {
            scene: row.scene,
            variant: row.variant,
            profile: row.profile,
            lights: row.lights?,
            width: row.width,
            height: row.height,
            frames: row.frames,
            frame_ms: row.frame_ms,
            time_vs_brute_force: None,
            wall_ms: row.wall_ms,
            wall_vs_brute_force: f64::NAN,
            scatter_ms: row.scatter_ms,
            scatter_vs_brute_force: None,
            error: ErrorMetrics {
                rmse: row.rmse,
                psnr_db: row.psnr_db.unwrap_or(f64::INFINITY),
                p99: row.p99,
                frac_over: row.frac_over,
            },
            truth_shadow: row.truth_shadow,
            truth_substeps: row.truth_substeps,
            bytes: row.bytes,
            memory: row.memory,
            scene_path: row.scene_path,
            stages: row.stages,
            passes: row
                .passes
                .into_iter()
                .map(|p| PassMedian {
                    name: p.name,
                    gpu_ms: p.gpu_ms,
                    cpu_record_us: p.cpu_record_us,
                    wall_ms: p.wall_ms,
                })
                .collect(),
        })
    }

    /// Stores the row of run `id`.
    pub fn save_row(&self, id: &str, settings: &str, row: &BenchRow) -> Result<(), String> {
        self.save(id, settings, row_json(row))
    }
}
