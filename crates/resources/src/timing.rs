//! Per-pass GPU time from timestamp queries, CPU record time, and the frame summary.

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
    /// CPU time of recording the whole frame (encoder to finished command buffer), microseconds.
    pub cpu_record_us: f64,
    /// Whether GPU times were measured.
    pub timestamps: bool,
    /// Submit-to-completion wall-clock milliseconds of the frame (in isolated mode, the sum
    /// of the passes').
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

/// Timestamp queries for the passes of one plan: a begin and an end query per timed pass.
#[derive(Debug)]
pub struct Timestamps {
    queries: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    read: wgpu::Buffer,
    /// Query pair index per pass, `None` for untimed passes (copies).
    slots: Vec<Option<u32>>,
    period_ns: f64,
}

impl Timestamps {
    /// Query sets for `timed[i]` passes; `None` when nothing is timed.
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue, timed: &[bool]) -> Option<Self> {
        let mut next = 0;
        let slots: Vec<Option<u32>> = timed
            .iter()
            .map(|&t| {
                t.then(|| {
                    next += 1;
                    next - 1
                })
            })
            .collect();
        if next == 0 {
            return None;
        }
        let count = next * 2;
        let bytes = u64::from(count) * 8;
        Some(Timestamps {
            queries: device.create_query_set(&wgpu::QuerySetDescriptor {
                label: Some("pass timestamps"),
                ty: wgpu::QueryType::Timestamp,
                count,
            }),
            resolve: device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("timestamp resolve"),
                size: bytes,
                usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
                mapped_at_creation: false,
            }),
            read: device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("timestamp readback"),
                size: bytes,
                usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }),
            slots,
            period_ns: f64::from(queue.get_timestamp_period()),
        })
    }

    /// The begin/end query indices of a pass.
    pub fn queries_of(&self, pass: usize) -> Option<(&wgpu::QuerySet, u32, u32)> {
        self.slots[pass].map(|s| (&self.queries, s * 2, s * 2 + 1))
    }

    /// Resolves every query into the readback buffer at the end of the frame.
    pub fn resolve(&self, encoder: &mut wgpu::CommandEncoder) {
        let count = self.resolve.size() as u32 / 8;
        encoder.resolve_query_set(&self.queries, 0..count, &self.resolve, 0);
        encoder.copy_buffer_to_buffer(&self.resolve, 0, &self.read, 0, self.resolve.size());
    }

    /// Waits for the frame and returns each pass's span relative to the earliest begin.
    pub fn read(&self, device: &wgpu::Device) -> Result<Vec<Option<GpuSpan>>, String> {
        let bytes = crate::readback::map_read(device, &self.read)?;
        let ticks: Vec<u64> = bytes
            .chunks_exact(8)
            .map(|c| u64::from_le_bytes(c.try_into().unwrap_or([0; 8])))
            .collect();
        let origin = ticks.iter().step_by(2).copied().min().unwrap_or(0);
        Ok(self
            .slots
            .iter()
            .map(|slot| {
                slot.map(|s| {
                    let at = |i: usize| ticks[i].wrapping_sub(origin) as f64 * self.period_ns;
                    GpuSpan {
                        begin_ns: at(s as usize * 2),
                        end_ns: at(s as usize * 2 + 1),
                    }
                })
            })
            .collect())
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
