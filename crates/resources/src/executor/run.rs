//! Running frames: the whole frame in one submission (timestamps and the frame's wall
//! clock), or each pass submitted and waited for alone (per-pass wall clock).

use super::Executor;
use crate::error::ExecError;
use crate::record::{record, record_range};
use crate::timing::{FrameStats, GpuSpan, PassStats};
use std::time::Instant;

impl Executor {
    /// Records a frame without submitting it (bind groups are built on first use after a
    /// rebuild or an import). Returns the command buffer and per-pass CPU record times (µs).
    pub fn record_frame(&mut self) -> Result<(wgpu::CommandBuffer, Vec<f64>), ExecError> {
        self.ensure_bound()?;
        Ok(record(&self.record_context(self.active_timestamps())))
    }

    /// Writes changed uniforms, records, submits, waits for the GPU (the frame's wall clock,
    /// submit to completion) and reads the GPU times of every pass where timing is on.
    pub fn run_frame(&mut self) -> Result<FrameStats, ExecError> {
        self.uniforms.upload(&self.gpu.queue)?;
        self.plan_skips();
        let (cpu_record_us, cpu, wall_ms) = self.validated(|ex| {
            let start = Instant::now();
            let (commands, cpu) = ex.record_frame()?;
            let cpu_record_us = start.elapsed().as_secs_f64() * 1e6;
            Ok((cpu_record_us, cpu, ex.submit_and_wait(commands)?))
        })?;
        let spans = match self.active_timestamps() {
            Some(t) => t
                .read(&self.gpu.device)
                .map_err(|message| ExecError::Wgpu {
                    during: "timestamp readback".into(),
                    message,
                })?,
            None => vec![None; self.plan.passes.len()],
        };
        // A skipped pass wrote no timestamps.
        let spans = spans
            .into_iter()
            .enumerate()
            .map(|(i, s)| s.filter(|_| !self.skipped(i)))
            .collect();
        self.note_cached_runs();
        let walls = vec![None; self.plan.passes.len()];
        Ok(FrameStats {
            passes: self.pass_stats(cpu, spans, walls),
            cpu_record_us,
            timestamps: self.has_timestamps(),
            wall_ms,
        })
    }

    /// Runs the frame one pass at a time, each recorded alone, submitted and waited for,
    /// and reports each pass's wall clock (`PassStats::wall_ms`; no GPU times; the frame's
    /// `wall_ms` is their sum). Serialising the passes costs a submit and a wait per pass,
    /// which is why this is a separate mode; it gives per-pass costs where timestamps are
    /// not trustworthy (lavapipe's around direct compute dispatches).
    pub fn run_frame_isolated(&mut self) -> Result<FrameStats, ExecError> {
        self.uniforms.upload(&self.gpu.queue)?;
        self.plan_skips();
        let (cpu, walls) = self.validated(|ex| {
            ex.ensure_bound()?;
            // Flush the uniform writes first so that the first pass's time is its own.
            ex.gpu.queue.submit(std::iter::empty());
            ex.wait()?;
            let count = ex.plan.passes.len();
            let (mut cpu, mut walls) = (Vec::with_capacity(count), Vec::with_capacity(count));
            for i in 0..count {
                if ex.skipped(i) {
                    cpu.push(0.0);
                    walls.push(None);
                    continue;
                }
                let (commands, us) = record_range(&ex.record_context(None), i..i + 1);
                cpu.extend(us);
                walls.push(Some(ex.submit_and_wait(commands)?));
            }
            Ok((cpu, walls))
        })?;
        self.note_cached_runs();
        let wall_ms = walls.iter().flatten().sum();
        let cpu_record_us = cpu.iter().sum();
        let spans = vec![None; self.plan.passes.len()];
        Ok(FrameStats {
            passes: self.pass_stats(cpu, spans, walls),
            cpu_record_us,
            timestamps: false,
            wall_ms,
        })
    }

    /// Runs `work` inside a validation error scope: its own error first, else what wgpu
    /// reported during it.
    fn validated<T>(
        &mut self,
        work: impl FnOnce(&mut Self) -> Result<T, ExecError>,
    ) -> Result<T, ExecError> {
        let scope = self
            .gpu
            .device
            .push_error_scope(wgpu::ErrorFilter::Validation);
        let done = work(self);
        let reported = pollster::block_on(scope.pop());
        let value = done?;
        match reported {
            Some(e) => Err(ExecError::Wgpu {
                during: "the frame".into(),
                message: e.to_string(),
            }),
            None => Ok(value),
        }
    }

    /// Submits `commands` and waits for them; wall-clock milliseconds from the submit to the
    /// wait's return.
    fn submit_and_wait(&self, commands: wgpu::CommandBuffer) -> Result<f64, ExecError> {
        let start = Instant::now();
        self.gpu.queue.submit([commands]);
        self.wait()?;
        Ok(start.elapsed().as_secs_f64() * 1e3)
    }

    fn wait(&self) -> Result<(), ExecError> {
        self.gpu
            .device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| ExecError::Wgpu {
                during: "waiting for the frame".into(),
                message: e.to_string(),
            })
    }

    /// Per-pass stats in plan order from the per-pass CPU record times, spans and walls.
    fn pass_stats(
        &self,
        cpu: Vec<f64>,
        gpu: Vec<Option<GpuSpan>>,
        wall: Vec<Option<f64>>,
    ) -> Vec<PassStats> {
        self.plan
            .passes
            .iter()
            .zip(cpu)
            .zip(gpu)
            .zip(wall)
            .map(|(((p, cpu_record_us), gpu), wall_ms)| PassStats {
                name: p.name.clone(),
                gpu,
                cpu_record_us,
                wall_ms,
            })
            .collect()
    }
}
