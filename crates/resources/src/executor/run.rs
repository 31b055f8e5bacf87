//! Running frames: the whole frame in one submission (timestamps and the frame's wall
//! clock), or each pass submitted and waited for alone (per-pass wall clock).

use super::Executor;
use crate::clock::Instant;
use crate::error::ExecError;
use crate::frames::Frames;
use crate::record::record_range;
use crate::timing::{FrameStats, GpuSpan, PassStats};
use std::time::Duration;

/// How long a finished frame's timestamps may take to arrive when another thread polls the
/// device and runs their map callback.
const MAP_CALLBACK_WAIT: Duration = Duration::from_secs(2);

impl Executor {
    /// Runs a frame and waits for it: [`Self::prepare_frame`], [`Self::encode_frame`] into
    /// an encoder of its own, submit, wait (the frame's wall clock, submit to completion),
    /// and the frame's stats with the GPU time of every pass where timing is on. Stats of
    /// earlier pipelined frames stay for [`Self::poll_stats`].
    pub fn run_frame(&mut self) -> Result<FrameStats, ExecError> {
        // Earlier frames holding every timestamp slot are waited for, so that this one is timed.
        if self.timing && self.frames.prepared.is_none() && self.ring_full() {
            self.finish_frames_keeping_stats()?;
        }
        let (id, wall_ms) = self.validated(|ex| {
            let mut encoder = ex.frame_encoder();
            let id = ex.encode_frame(&mut encoder)?;
            Ok((id, ex.submit_and_wait(encoder.finish())?))
        })?;
        self.collect_until(|frames| frames.is_ready(id))?;
        let mut stats = self.frames.take(id).ok_or_else(|| ExecError::Wgpu {
            during: "timestamp readback".into(),
            message: format!("the GPU times of {id} did not arrive"),
        })?;
        stats.wall_ms = wall_ms;
        Ok(stats)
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
                let mut encoder = ex.frame_encoder();
                cpu.extend(record_range(
                    &ex.record_context(None),
                    &mut encoder,
                    i..i + 1,
                ));
                walls.push(Some(ex.submit_and_wait(encoder.finish())?));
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
    pub(super) fn validated<T>(
        &mut self,
        work: impl FnOnce(&mut Self) -> Result<T, ExecError>,
    ) -> Result<T, ExecError> {
        let scope = self
            .gpu
            .device
            .push_error_scope(wgpu::ErrorFilter::Validation);
        let done = work(self);
        let reported = crate::error_scope::pop(scope);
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

    /// Waits for the GPU; the stats of what finished stay for [`Self::poll_stats`].
    pub(super) fn finish_frames_keeping_stats(&mut self) -> Result<(), ExecError> {
        self.wait()?;
        self.frames.submissions.clear();
        self.collect_until(|frames| !frames.any_in_flight())
    }

    /// Collects the frames whose GPU times have arrived until `done` holds, a bounded while:
    /// another thread polling the same device may be running their map callbacks right now,
    /// so the times of a frame the GPU has finished can arrive moments later. On the web it
    /// collects once: the browser runs map callbacks only between tasks, so waiting would spin
    /// until the deadline with nothing arriving (a rebuild then counts the frames untimed).
    fn collect_until(&mut self, done: impl Fn(&Frames) -> bool) -> Result<(), ExecError> {
        self.frames.collect(self.timestamps.as_mut());
        if cfg!(target_arch = "wasm32") {
            return Ok(());
        }
        let deadline = Instant::now() + MAP_CALLBACK_WAIT;
        while !done(&self.frames) && Instant::now() < deadline {
            std::thread::yield_now();
            self.wait()?;
            self.frames.collect(self.timestamps.as_mut());
        }
        Ok(())
    }

    fn ring_full(&self) -> bool {
        self.timestamps.as_ref().is_some_and(|r| !r.has_free())
    }

    pub(super) fn wait(&self) -> Result<(), ExecError> {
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
    pub(super) fn pass_stats(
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
