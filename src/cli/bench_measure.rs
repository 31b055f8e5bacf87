//! One bench run measured under a clock: warm-up, timed frames, per-pass and per-stage
//! medians, the frame's wall clock, the plan's memory, the radiance for the error metrics.

use super::pixel_check::check_frame;
use clap::ValueEnum;
use epigraph_frame::stages::{stage_of, STAGES};
use epigraph_frame::timing::{frame_median_ms, frame_wall_median_ms, pass_medians, PassMedian};
use epigraph_frame::{FrameDriver, FrameSpec};
use epigraph_graph::accounting::Accounting;
use epigraph_graph::plan::Plan;
use epigraph_resources::{Gpu, Readback};
use epigraph_scene::Scene;
use serde::{Deserialize, Serialize};

/// Where stage and pass times come from.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Clock {
    /// GPU timestamps around each pass of a whole frame, plus the frame's wall clock.
    #[default]
    Timestamps,
    /// Each pass submitted and waited for alone: per-pass wall clock.
    Isolated,
}

impl Clock {
    /// The name `--clock` takes and the JSON records.
    pub fn name(self) -> &'static str {
        match self {
            Clock::Timestamps => "timestamps",
            Clock::Isolated => "isolated",
        }
    }

    /// A stage's time under this clock.
    pub fn stage_ms(self, stage: &StageTime) -> Option<f64> {
        match self {
            Clock::Timestamps => stage.gpu_ms,
            Clock::Isolated => stage.wall_ms,
        }
    }
}

/// One stage's median times (sums of its passes' medians).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct StageTime {
    /// Stage name (`epigraph_frame::stages::STAGES`).
    pub stage: String,
    /// GPU milliseconds; `None` without timestamps.
    pub gpu_ms: Option<f64>,
    /// Wall-clock milliseconds of its passes run alone; `None` unless the clock is isolated.
    pub wall_ms: Option<f64>,
}

/// What one run measured.
pub struct Measured {
    /// Width and height rendered.
    pub screen: [u32; 2],
    /// Median summed GPU timestamps per frame, `None` without them (or isolated).
    pub frame_ms: Option<f64>,
    /// Median frame wall clock, submit to completion.
    pub wall_ms: f64,
    /// The scattering stages' time under the clock.
    pub scatter_ms: Option<f64>,
    /// Per-stage medians.
    pub stages: Vec<StageTime>,
    /// Per-pass medians.
    pub passes: Vec<PassMedian>,
    /// Bytes the executor allocated.
    pub bytes: u64,
    /// The plan's memory figures.
    pub memory: MemoryFigures,
    /// Whether the scene passes drew meshes (`raster` 1) rather than ray-casting.
    pub raster: bool,
    /// The linear radiance of the last frame.
    pub radiance: Readback,
}

/// A plan's memory figures (`Plan::memory`) and the technique's share of them under the
/// GDC 2013 slides' rule (`Accounting::slides`), in bytes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct MemoryFigures {
    /// Every live non-imported resource, each on its own.
    pub requested_bytes: u64,
    /// What the plan allocates with aliasing: texture slots and the buffer arena.
    pub allocated_bytes: u64,
    /// The most bytes alive at any one pass.
    pub peak_live_bytes: u64,
    /// The host's imported resources.
    pub imported_bytes: u64,
    /// The technique's resources, each on its own (the slides' figure).
    pub technique_bytes: u64,
    /// The technique's resources as aliasing holds them.
    pub technique_aliased_bytes: u64,
}

impl MemoryFigures {
    /// The figures of `plan`.
    pub fn of(plan: &Plan) -> MemoryFigures {
        let m = &plan.memory;
        let technique = Accounting::slides().technique(plan);
        MemoryFigures {
            requested_bytes: m.requested_bytes,
            allocated_bytes: m.allocated_bytes,
            peak_live_bytes: m.peak_live_bytes,
            imported_bytes: m.imported_bytes,
            technique_bytes: technique.requested_bytes,
            technique_aliased_bytes: technique.allocated_bytes,
        }
    }
}

/// Runs `warmup` untimed frames, then `frames` timed ones under `clock`.
pub fn measure(
    gpu: &Gpu,
    scene: &Scene,
    spec: &FrameSpec,
    (warmup, frames): (usize, usize),
    clock: Clock,
) -> Result<Measured, String> {
    let mut driver = FrameDriver::new(gpu, scene, spec).map_err(|e| e.to_string())?;
    let mut run = |count| match clock {
        Clock::Timestamps => driver.run_frames(count, |_| ()),
        Clock::Isolated => driver.run_frames_isolated(count, |_| ()),
    };
    run(warmup).map_err(|e| e.to_string())?;
    let stats = run(frames.max(1)).map_err(|e| e.to_string())?;
    check_frame(&driver)?;
    let passes = pass_medians(&stats);
    let stages = stage_times(&passes, |name| stage_of(driver.plan(), name));
    Ok(Measured {
        screen: driver.screen(),
        frame_ms: frame_median_ms(&stats),
        wall_ms: frame_wall_median_ms(&stats).ok_or_else(|| "no frame was run".to_owned())?,
        scatter_ms: scatter_ms(&stages, clock),
        stages,
        passes,
        bytes: driver.allocated_bytes(),
        memory: MemoryFigures::of(driver.plan()),
        raster: driver.plan().params.get("raster") == Some(&1.0),
        radiance: driver.radiance().map_err(|e| e.to_string())?,
    })
}

/// The scattering stages alone: the frame without the scene passes, the point-light table
/// and the tonemap, which every variant shares.
fn scatter_ms(stages: &[StageTime], clock: Clock) -> Option<f64> {
    const SHARED: [&str; 3] = ["scene", "point-light table", "tonemap"];
    stages
        .iter()
        .filter(|s| !SHARED.contains(&s.stage.as_str()))
        .map(|s| clock.stage_ms(s))
        .sum()
}

/// Median GPU and wall ms per stage, in [`STAGES`] order, stages without passes left out;
/// `stage` names the stage of a pass. A stage's time is the sum of its timed passes (copies
/// write no timestamps, a cached pass does not run), as the frame's time is; `None` when
/// none of them was timed.
fn stage_times<'a>(passes: &[PassMedian], stage: impl Fn(&str) -> &'a str) -> Vec<StageTime> {
    STAGES
        .iter()
        .chain(std::iter::once(&"other"))
        .filter_map(|&name| {
            let in_stage: Vec<&PassMedian> =
                passes.iter().filter(|p| stage(&p.name) == name).collect();
            (!in_stage.is_empty()).then(|| StageTime {
                stage: name.to_owned(),
                gpu_ms: timed_sum(in_stage.iter().map(|p| p.gpu_ms)),
                wall_ms: timed_sum(in_stage.iter().map(|p| p.wall_ms)),
            })
        })
        .collect()
}

/// The sum of the values there are; `None` when there are none.
fn timed_sum(values: impl Iterator<Item = Option<f64>>) -> Option<f64> {
    values.fold(None, |sum, v| match (sum, v) {
        (s, None) => s,
        (s, Some(v)) => Some(s.unwrap_or(0.0) + v),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pass(name: &str, gpu_ms: Option<f64>, wall_ms: Option<f64>) -> PassMedian {
        PassMedian {
            name: name.into(),
            gpu_ms,
            cpu_record_us: 1.0,
            wall_ms,
        }
    }

    /// The stage tags the shipped graphs give these passes.
    fn tag(pass: &str) -> &'static str {
        match pass {
            "camera" => "scene",
            "scatter/ray_march_spot" => "ray march",
            "scatter/interpolate" => "interpolation",
            "tonemap" => "tonemap",
            _ => "other",
        }
    }

    #[test]
    fn scattering_time_leaves_the_shared_stages_out_under_either_clock() {
        let passes = [
            pass("camera", Some(1.0), Some(10.0)),
            pass("scatter/ray_march_spot", Some(2.0), Some(20.0)),
            pass("scatter/interpolate", Some(3.0), Some(30.0)),
            pass("tonemap", Some(4.0), Some(40.0)),
        ];
        let stages = stage_times(&passes, tag);
        let names: Vec<&str> = stages.iter().map(|s| s.stage.as_str()).collect();
        assert_eq!(names, ["scene", "ray march", "interpolation", "tonemap"]);
        assert_eq!(scatter_ms(&stages, Clock::Timestamps), Some(5.0));
        assert_eq!(scatter_ms(&stages, Clock::Isolated), Some(50.0));
        // A stage none of whose passes has a figure has none; an untimed pass (a copy)
        // beside timed ones adds nothing.
        let stages = stage_times(&[pass("scatter/interpolate", None, Some(1.0))], tag);
        assert_eq!(scatter_ms(&stages, Clock::Timestamps), None);
        let passes = [
            pass("scatter/ray_march_spot", Some(2.0), Some(20.0)),
            pass("scatter/ray_march_spot", None, None),
        ];
        let stages = stage_times(&passes, tag);
        assert_eq!(stages[0].gpu_ms, Some(2.0));
        assert_eq!(scatter_ms(&stages, Clock::Isolated), Some(20.0));
    }
}
