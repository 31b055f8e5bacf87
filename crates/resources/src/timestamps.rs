//! Timestamp queries in a ring of slots, each with its own query set, resolve buffer and
//! readback buffer: a frame's GPU times are mapped once its submission finishes and read
//! frames later, so that no frame waits for them.

use crate::timing::GpuSpan;
use std::sync::{Arc, OnceLock};

/// Frames whose GPU times can be in flight at once; a frame prepared while every slot is
/// in flight is recorded without timestamps.
pub const TIMING_RING: usize = 3;

/// What a slot holds.
#[derive(Debug)]
enum State {
    Free,
    /// Taken by the frame being prepared.
    Reserved,
    /// Resolved in an encoder; the map callback sets the flag (true: mapped) after submit.
    InFlight(Arc<OnceLock<bool>>),
}

#[derive(Debug)]
struct Slot {
    queries: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    read: wgpu::Buffer,
    state: State,
}

/// What [`TimingRing::take`] found in a slot.
#[derive(Debug, PartialEq)]
pub(crate) enum Taken {
    /// Still on the GPU or waiting for its map.
    Pending,
    /// Each pass's span relative to the frame's earliest begin.
    Spans(Vec<Option<GpuSpan>>),
    /// The map failed or the encoder was dropped unsubmitted; the slot is free again.
    Lost,
}

/// The timestamp slots of one plan: a begin and an end query per timed pass in each.
#[derive(Debug)]
pub(crate) struct TimingRing {
    slots: Vec<Slot>,
    /// Query pair index per pass, `None` for untimed passes (copies).
    pairs: Vec<Option<u32>>,
    period_ns: f64,
}

impl TimingRing {
    /// [`TIMING_RING`] slots for the `timed[i]` passes; `None` when nothing is timed.
    pub(crate) fn new(device: &wgpu::Device, queue: &wgpu::Queue, timed: &[bool]) -> Option<Self> {
        let mut next = 0;
        let pairs: Vec<Option<u32>> = timed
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
        let slots = (0..TIMING_RING)
            .map(|_| Slot {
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
                state: State::Free,
            })
            .collect();
        Some(TimingRing {
            slots,
            pairs,
            period_ns: f64::from(queue.get_timestamp_period()),
        })
    }

    /// Takes a free slot for the frame being prepared; `None` when all are in flight.
    pub(crate) fn reserve(&mut self) -> Option<usize> {
        let i = self
            .slots
            .iter()
            .position(|s| matches!(s.state, State::Free))?;
        self.slots[i].state = State::Reserved;
        Some(i)
    }

    /// Gives back a reserved slot that no frame was encoded with.
    pub(crate) fn release(&mut self, slot: usize) {
        if let Some(s) = self.slots.get_mut(slot) {
            if matches!(s.state, State::Reserved) {
                s.state = State::Free;
            }
        }
    }

    /// The query set and begin/end indices of a pass in `slot`.
    pub(crate) fn queries_of(
        &self,
        slot: usize,
        pass: usize,
    ) -> Option<(&wgpu::QuerySet, u32, u32)> {
        let pair = self.pairs.get(pass).copied().flatten()?;
        Some((&self.slots[slot].queries, pair * 2, pair * 2 + 1))
    }

    /// Resolves the slot's queries at the end of the frame and has its readback buffer
    /// mapped once the encoder's commands are submitted and done.
    pub(crate) fn resolve(&mut self, slot: usize, encoder: &mut wgpu::CommandEncoder) {
        let s = &mut self.slots[slot];
        let count = (s.resolve.size() / 8) as u32;
        encoder.resolve_query_set(&s.queries, 0..count, &s.resolve, 0);
        encoder.copy_buffer_to_buffer(&s.resolve, 0, &s.read, 0, s.resolve.size());
        let flag = Arc::new(OnceLock::new());
        let set = Arc::clone(&flag);
        encoder.map_buffer_on_submit(&s.read, wgpu::MapMode::Read, .., move |r| {
            let _ = set.set(r.is_ok());
        });
        s.state = State::InFlight(flag);
    }

    /// The spans of the frame resolved into `slot` once mapped (the slot is then free).
    /// The device must have been polled for the map callback to run.
    pub(crate) fn take(&mut self, slot: usize) -> Taken {
        let s = &mut self.slots[slot];
        let State::InFlight(flag) = &mut s.state else {
            return Taken::Lost;
        };
        // Unique: the callback ran or was dropped with an encoder never submitted.
        let Some(done) = Arc::get_mut(flag) else {
            return Taken::Pending;
        };
        let mapped = done.get().copied().unwrap_or(false);
        s.state = State::Free;
        if !mapped {
            return Taken::Lost;
        }
        let ticks: Vec<u64> = match s.read.get_mapped_range(..) {
            Ok(view) => view
                .chunks_exact(8)
                .map(|c| u64::from_le_bytes(c.try_into().unwrap_or([0; 8])))
                .collect(),
            Err(_) => Vec::new(),
        };
        s.read.unmap();
        if ticks.len() < self.pairs.iter().flatten().count() * 2 {
            return Taken::Lost;
        }
        Taken::Spans(spans(&ticks, &self.pairs, self.period_ns))
    }

    /// Whether a slot is free for the next frame.
    pub(crate) fn has_free(&self) -> bool {
        self.slots.iter().any(|s| matches!(s.state, State::Free))
    }
}

/// Each pass's span relative to the earliest begin, from raw ticks (begin, end per pair).
fn spans(ticks: &[u64], pairs: &[Option<u32>], period_ns: f64) -> Vec<Option<GpuSpan>> {
    let origin = ticks.iter().step_by(2).copied().min().unwrap_or(0);
    let at = |i: usize| ticks[i].wrapping_sub(origin) as f64 * period_ns;
    pairs
        .iter()
        .map(|pair| {
            pair.map(|p| GpuSpan {
                begin_ns: at(p as usize * 2),
                end_ns: at(p as usize * 2 + 1),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spans_start_at_the_earliest_begin_and_scale_by_the_period() {
        let ticks = [110, 130, 100, 105];
        let got = spans(&ticks, &[Some(1), None, Some(0)], 2.0);
        assert_eq!(
            got,
            [
                Some(GpuSpan {
                    begin_ns: 0.0,
                    end_ns: 10.0
                }),
                None,
                Some(GpuSpan {
                    begin_ns: 20.0,
                    end_ns: 60.0
                }),
            ]
        );
    }
}
