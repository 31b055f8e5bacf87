//! What a frame cost: per-pass GPU spans and CPU record times, and the frame summary.

use std::fmt;

/// GPU start and end of a pass, in nanoseconds after the frame's first timestamp.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GpuSpan {
    /// Start.
    pub begin_ns: f64,
    /// End.
    pub end_ns: f64,
}

impl GpuSpan {
    /// Duration in milliseconds.
    pub fn ms(&self) -> f64 {
        (self.end_ns - self.begin_ns) * 1e-6
    }
}

/// One pass of a frame.
#[derive(Debug, Clone, PartialEq)]
pub struct PassStats {
    /// Pass name.
    pub name: String,
    /// GPU span; `None` without TIMESTAMP_QUERY and for copies.
    pub gpu: Option<GpuSpan>,
    /// CPU time spent recording it, microseconds.
    pub cpu_record_us: f64,
    /// Submit-to-completion wall-clock milliseconds of the pass run alone
    /// ([`crate::Executor::run_frame_isolated`]); `None` in a normal frame.
    pub wall_ms: Option<f64>,
}

/// What a frame cost.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameStats {
    /// Passes in execution order.
    pub passes: Vec<PassStats>,
    /// CPU time of recording the whole frame into its encoder, microseconds.
    pub cpu_record_us: f64,
    /// Whether GPU times were measured.
    pub timestamps: bool,
    /// Milliseconds the frame took: from submit to completion for `run_frame`, the sum of the
    /// passes' for `run_frame_isolated`, the GPU span from the first pass's start to the
    /// last one's end for a frame encoded into the host's encoder (0 untimed: no clock sees
    /// such a frame finish without waiting for it).
    pub wall_ms: f64,
}

impl FrameStats {
    /// Sum of per-pass GPU times in milliseconds, `None` without timestamps.
    pub fn gpu_ms(&self) -> Option<f64> {
        self.timestamps.then(|| {
            self.passes
                .iter()
                .filter_map(|p| p.gpu)
                .map(|g| g.ms())
                .sum()
        })
    }

    /// The stats of a pass by name.
    pub fn pass(&self, name: &str) -> Option<&PassStats> {
        self.passes.iter().find(|p| p.name == name)
    }
}

impl fmt::Display for FrameStats {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let width = self
            .passes
            .iter()
            .map(|p| p.name.len())
            .max()
            .unwrap_or(4)
            .max(5);
        writeln!(f, "{:<width$}  {:>10}  {:>10}", "pass", "gpu ms", "cpu us")?;
        for p in &self.passes {
            let gpu = p.gpu.map_or("-".to_owned(), |g| format!("{:.4}", g.ms()));
            writeln!(
                f,
                "{:<width$}  {:>10}  {:>10.1}",
                p.name, gpu, p.cpu_record_us
            )?;
        }
        let gpu = self
            .gpu_ms()
            .map_or("-".to_owned(), |ms| format!("{ms:.4}"));
        write!(
            f,
            "{:<width$}  {:>10}  {:>10.1}",
            "total", gpu, self.cpu_record_us
        )?;
        if !self.timestamps {
            write!(
                f,
                "\n(no GPU times: timing is off or the device lacks TIMESTAMP_QUERY)"
            )?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_lists_passes_and_totals() {
        let stats = FrameStats {
            passes: vec![
                PassStats {
                    name: "a".into(),
                    gpu: Some(GpuSpan {
                        begin_ns: 0.0,
                        end_ns: 1_500_000.0,
                    }),
                    cpu_record_us: 3.0,
                    wall_ms: None,
                },
                PassStats {
                    name: "copy".into(),
                    gpu: None,
                    cpu_record_us: 1.0,
                    wall_ms: None,
                },
            ],
            cpu_record_us: 5.0,
            timestamps: true,
            wall_ms: 2.0,
        };
        assert_eq!(stats.gpu_ms(), Some(1.5));
        let text = stats.to_string();
        assert_eq!(
            text,
            "pass       gpu ms      cpu us\n\
             a          1.5000         3.0\n\
             copy            -         1.0\n\
             total      1.5000         5.0"
        );
    }
}
