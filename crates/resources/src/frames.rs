//! Frame bookkeeping: numbers, the frame being prepared, frames whose GPU times are still in
//! flight, and finished stats waiting for the host to poll them.

use crate::timestamps::{Taken, TimingRing};
use crate::timing::FrameStats;
use std::collections::VecDeque;
use std::fmt;

/// Finished frames' stats kept until polled; older ones are dropped first.
pub const STATS_KEPT: usize = 64;

/// The number of a frame, counted from 1 for each executor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct FrameId(pub u64);

impl fmt::Display for FrameId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "frame {}", self.0)
    }
}

/// A frame prepared and not yet encoded.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Prepared {
    pub(crate) id: FrameId,
    /// Its timestamp slot; `None` untimed.
    pub(crate) slot: Option<usize>,
}

/// An encoded frame waiting for its GPU times.
#[derive(Debug)]
struct InFlight {
    id: FrameId,
    slot: usize,
    /// Everything but the GPU spans.
    stats: FrameStats,
    /// Passes not recorded (their spans stay `None`).
    skipped: Vec<bool>,
}

/// The executor's frames.
#[derive(Debug, Default)]
pub(crate) struct Frames {
    last: u64,
    pub(crate) prepared: Option<Prepared>,
    in_flight: Vec<InFlight>,
    ready: VecDeque<(FrameId, FrameStats)>,
    /// Submissions of `submit_frame` not yet waited for, oldest first.
    pub(crate) submissions: VecDeque<wgpu::SubmissionIndex>,
}

impl Frames {
    /// The next frame's number.
    pub(crate) fn next_id(&mut self) -> FrameId {
        self.last += 1;
        FrameId(self.last)
    }

    /// Notes an encoded frame: its stats are ready now when untimed, else once `slot` maps.
    pub(crate) fn encoded(
        &mut self,
        id: FrameId,
        slot: Option<usize>,
        stats: FrameStats,
        skipped: Vec<bool>,
    ) {
        match slot {
            Some(slot) => self.in_flight.push(InFlight {
                id,
                slot,
                stats,
                skipped,
            }),
            None => self.finished(id, stats),
        }
    }

    /// Moves every frame whose GPU times have arrived to the finished stats; a frame whose
    /// readback was lost is finished without GPU times.
    pub(crate) fn collect(&mut self, ring: Option<&mut TimingRing>) {
        let Some(ring) = ring else {
            // No ring (a rebuild dropped it): nothing more will arrive.
            for f in std::mem::take(&mut self.in_flight) {
                self.finished(f.id, untimed(f.stats));
            }
            return;
        };
        let mut i = 0;
        while i < self.in_flight.len() {
            let taken = ring.take(self.in_flight[i].slot);
            if taken == Taken::Pending {
                i += 1;
                continue;
            }
            let InFlight {
                id,
                mut stats,
                skipped,
                ..
            } = self.in_flight.remove(i);
            match taken {
                Taken::Spans(spans) => {
                    for ((pass, span), skipped) in stats.passes.iter_mut().zip(spans).zip(skipped) {
                        pass.gpu = span.filter(|_| !skipped);
                    }
                    stats.wall_ms = stats
                        .passes
                        .iter()
                        .filter_map(|p| p.gpu)
                        .map(|g| g.end_ns * 1e-6)
                        .fold(0.0, f64::max);
                }
                _ => stats = untimed(stats),
            }
            self.finished(id, stats);
        }
    }

    /// Whether any encoded frame still waits for its GPU times.
    pub(crate) fn any_in_flight(&self) -> bool {
        !self.in_flight.is_empty()
    }

    /// Takes the finished stats, in frame order.
    pub(crate) fn drain(&mut self) -> Vec<(FrameId, FrameStats)> {
        let mut done: Vec<_> = self.ready.drain(..).collect();
        done.sort_by_key(|(id, _)| *id);
        done
    }

    /// Takes one frame's finished stats.
    /// Whether the stats of `id` have arrived.
    pub(crate) fn is_ready(&self, id: FrameId) -> bool {
        self.ready.iter().any(|(f, _)| *f == id)
    }

    pub(crate) fn take(&mut self, id: FrameId) -> Option<FrameStats> {
        let at = self.ready.iter().position(|(f, _)| *f == id)?;
        self.ready.remove(at).map(|(_, stats)| stats)
    }

    fn finished(&mut self, id: FrameId, stats: FrameStats) {
        if self.ready.len() == STATS_KEPT {
            self.ready.pop_front();
        }
        self.ready.push_back((id, stats));
    }
}

fn untimed(mut stats: FrameStats) -> FrameStats {
    stats.timestamps = false;
    stats
}
