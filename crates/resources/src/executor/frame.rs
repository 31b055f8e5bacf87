//! The frame loop a host embeds: prepare a frame, encode it into the host's encoder, submit
//! it with the host's own work, and poll the stats of finished frames; nothing here waits
//! for the GPU except [`Executor::finish_frames`] and the throttle of
//! [`Executor::submit_frame`].

use super::Executor;
use crate::clock::Instant;
use crate::error::ExecError;
use crate::frames::{FrameId, Prepared};
use crate::record::record_range;
use crate::timing::FrameStats;

/// Frames [`Executor::submit_frame`] lets run on the GPU while the CPU prepares the next.
pub const FRAMES_IN_FLIGHT: usize = 2;

impl Executor {
    /// Prepares the next frame: writes the uniforms set since the last frame, decides which
    /// cached passes it skips, rebinds the passes whose imports changed and takes a
    /// timestamp slot (none when every slot still waits for an earlier frame's times: that
    /// frame is then untimed). Called again before [`Self::encode_frame`], it prepares the
    /// same frame again, with the latest uniforms and imports.
    pub fn prepare_frame(&mut self) -> Result<FrameId, ExecError> {
        self.check_geometry_set()?;
        self.uniforms.upload(&self.gpu.queue)?;
        self.plan_skips();
        self.ensure_bound()?;
        self.collect_stats()?;
        let mut frame = match self.frames.prepared.take() {
            Some(f) => f,
            None => Prepared {
                id: self.frames.next_id(),
                slot: None,
            },
        };
        let timing = self.timing;
        if let Some(ring) = self.timestamps.as_mut() {
            match (frame.slot, timing) {
                (None, true) => frame.slot = ring.reserve(),
                (Some(slot), false) => {
                    ring.release(slot);
                    frame.slot = None;
                }
                _ => {}
            }
        }
        self.frames.prepared = Some(frame);
        Ok(frame.id)
    }

    /// Records the prepared frame (preparing it first if [`Self::prepare_frame`] was not
    /// called) into the host's `encoder`, after whatever the host recorded there and before
    /// whatever it records next. Submitting the encoder runs the frame; its timestamps are
    /// resolved into the frame's readback slot, mapped once the submission is done, and
    /// reach [`Self::poll_stats`] frames later. The frame counts as run for the cached-pass
    /// decision, so an encoder dropped unsubmitted loses its GPU times and leaves a cached
    /// pass unrun until its uniforms change or a rebuild. wgpu reports validation errors of
    /// the recorded commands when the host finishes the encoder.
    pub fn encode_frame(
        &mut self,
        encoder: &mut wgpu::CommandEncoder,
    ) -> Result<FrameId, ExecError> {
        let frame = match self.frames.prepared {
            Some(f) => f,
            None => {
                self.prepare_frame()?;
                self.frames.prepared.ok_or_else(|| ExecError::Wgpu {
                    during: "encoding".into(),
                    message: "no frame was prepared".into(),
                })?
            }
        };
        self.frames.prepared = None;
        let start = Instant::now();
        let count = self.plan.passes.len();
        let cpu = record_range(&self.record_context(frame.slot), encoder, 0..count);
        if let (Some(slot), Some(ring)) = (frame.slot, self.timestamps.as_mut()) {
            ring.resolve(slot, encoder);
        }
        let cpu_record_us = start.elapsed().as_secs_f64() * 1e6;
        self.note_cached_runs();
        let stats = FrameStats {
            passes: self.pass_stats(cpu, vec![None; count], vec![None; count]),
            cpu_record_us,
            timestamps: frame.slot.is_some(),
            wall_ms: 0.0,
        };
        self.frames
            .encoded(frame.id, frame.slot, stats, self.skip.clone());
        Ok(frame.id)
    }

    /// The stats of the frames finished since the last call, in frame order, each with its
    /// number; never waits (it polls the device once). A frame's stats arrive once its GPU
    /// times are read back, typically a frame or two after it was submitted (an untimed
    /// frame's at once); the last [`crate::STATS_KEPT`] unpolled ones are kept.
    pub fn poll_stats(&mut self) -> Result<Vec<(FrameId, FrameStats)>, ExecError> {
        self.collect_stats()?;
        Ok(self.frames.drain())
    }

    /// Waits for every submitted frame to finish on the GPU and returns the stats not yet
    /// polled, as [`Self::poll_stats`] does (a frame encoded into an encoder not yet
    /// submitted stays pending).
    pub fn finish_frames(&mut self) -> Result<Vec<(FrameId, FrameStats)>, ExecError> {
        self.finish_frames_keeping_stats()?;
        Ok(self.frames.drain())
    }

    /// Prepares, encodes and submits a frame in an encoder of its own without waiting for
    /// it, except to keep at most [`FRAMES_IN_FLIGHT`] of its frames on the GPU; the stats
    /// come from [`Self::poll_stats`]. The pipelined counterpart of `run_frame` for a host
    /// with no passes of its own; wgpu's validation errors are returned, as by `run_frame`.
    pub fn submit_frame(&mut self) -> Result<FrameId, ExecError> {
        let id = self.validated(|ex| {
            let mut encoder = ex.frame_encoder();
            let id = ex.encode_frame(&mut encoder)?;
            let index = ex.gpu.queue.submit([encoder.finish()]);
            ex.frames.submissions.push_back(index);
            Ok(id)
        })?;
        while self.frames.submissions.len() > FRAMES_IN_FLIGHT {
            if let Some(oldest) = self.frames.submissions.pop_front() {
                self.gpu
                    .device
                    .poll(wgpu::PollType::Wait {
                        submission_index: Some(oldest),
                        timeout: None,
                    })
                    .map_err(|e| ExecError::Wgpu {
                        during: "waiting for an earlier frame".into(),
                        message: e.to_string(),
                    })?;
            }
        }
        Ok(id)
    }

    /// An encoder labelled for a frame.
    pub(super) fn frame_encoder(&self) -> wgpu::CommandEncoder {
        self.gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("frame"),
            })
    }

    /// Runs the map callbacks of finished frames (and lets wgpu free what they used) and
    /// moves their stats to the finished ones.
    fn collect_stats(&mut self) -> Result<(), ExecError> {
        if !self.frames.any_in_flight() {
            return Ok(());
        }
        self.gpu
            .device
            .poll(wgpu::PollType::Poll)
            .map_err(|e| ExecError::Wgpu {
                during: "polling for frame stats".into(),
                message: e.to_string(),
            })?;
        self.frames.collect(self.timestamps.as_mut());
        Ok(())
    }
}
