//! The last frames' GPU times by stage and by light, and the frame rate, for the overlay and
//! `--fps-report`.

use crate::lights::rendered_light_of;
use epigraph_frame::stages::{stage_of, STAGES};
use epigraph_graph::plan::Plan;
use epigraph_resources::FrameStats;
use std::collections::VecDeque;
use std::time::{Duration, Instant};

/// Frames the chart keeps.
pub const KEPT: usize = 120;

/// One frame's GPU milliseconds per stage, in [`stage_names`] order.
pub type StageTimes = Vec<f64>;

/// Stage names in frame order, "other" last.
pub fn stage_names() -> Vec<&'static str> {
    STAGES.iter().copied().chain(["other"]).collect()
}

/// What the viewer remembers of recent frames.
#[derive(Debug, Default)]
pub struct History {
    /// GPU times per stage of the last [`KEPT`] timed frames, oldest first.
    pub stages: VecDeque<StageTimes>,
    /// GPU times per rendered light of the same frames (index k: the k-th light the frame
    /// renders, its passes summed: [`rendered_light_of`]).
    pub lights: VecDeque<Vec<f64>>,
    /// Instants frames were presented, the last second's.
    presented: VecDeque<Instant>,
    /// Frames presented in all.
    pub frames: usize,
    /// The last frame's interval, milliseconds.
    pub frame_ms: f64,
}

impl History {
    /// Adds a timed frame's stats (untimed frames are left out of the chart).
    pub fn add_stats(&mut self, plan: &Plan, stats: &FrameStats) {
        if !stats.timestamps {
            return;
        }
        let names = stage_names();
        let mut times = vec![0.0; names.len()];
        let mut lights = Vec::new();
        for pass in &stats.passes {
            let Some(span) = pass.gpu else { continue };
            let stage = stage_of(plan, &pass.name);
            let i = names
                .iter()
                .position(|n| *n == stage)
                .unwrap_or(names.len() - 1);
            times[i] += span.ms();
            let light = rendered_light_of(&pass.name);
            if lights.len() <= light {
                lights.resize(light + 1, 0.0);
            }
            lights[light] += span.ms();
        }
        self.stages.push_back(times);
        self.lights.push_back(lights);
        while self.stages.len() > KEPT {
            self.stages.pop_front();
            self.lights.pop_front();
        }
    }

    /// Notes that a frame was presented now.
    pub fn presented(&mut self) {
        let now = Instant::now();
        if let Some(last) = self.presented.back() {
            self.frame_ms = now.duration_since(*last).as_secs_f64() * 1e3;
        }
        self.frames += 1;
        self.presented.push_back(now);
        while self
            .presented
            .front()
            .is_some_and(|t| now.duration_since(*t) > Duration::from_secs(1))
        {
            self.presented.pop_front();
        }
    }

    /// Frames per second over the last second.
    pub fn fps(&self) -> f64 {
        match (self.presented.front(), self.presented.back()) {
            (Some(a), Some(b)) if self.presented.len() > 1 => {
                (self.presented.len() - 1) as f64 / b.duration_since(*a).as_secs_f64().max(1e-9)
            }
            _ => 0.0,
        }
    }
}
