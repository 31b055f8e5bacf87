//! Memory reuse: physical texture slots for compatible textures with disjoint lifetimes, and
//! offsets into one buffer arena.

use std::collections::{BTreeSet, HashMap};
use std::hash::Hash;

/// Inclusive range of pass indices during which a resource must keep its memory.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Interval {
    /// First pass index.
    pub first: usize,
    /// Last pass index.
    pub last: usize,
}

impl Interval {
    /// Whether both ranges share a pass.
    pub fn overlaps(&self, other: &Interval) -> bool {
        self.first <= other.last && other.first <= self.last
    }
}

/// A texture asking for a slot: textures of one class may share slots.
#[derive(Debug, Clone)]
pub(crate) struct SlotRequest<K> {
    /// Compatibility class (descriptor without usage).
    pub class: K,
    /// When it is alive.
    pub live: Interval,
    /// Gets a slot of its own (imports, exports, history).
    pub dedicated: bool,
}

/// Slot index of each request. Dedicated requests get their own slots first; the others are
/// swept in order of first use, taking the lowest free slot of their class, so each class
/// uses exactly as many slots as it has textures alive at once.
pub(crate) fn assign_slots<K: Eq + Hash + Clone>(requests: &[SlotRequest<K>]) -> Vec<usize> {
    let mut slot = vec![usize::MAX; requests.len()];
    let mut next = 0usize;
    for (i, r) in requests.iter().enumerate() {
        if r.dedicated {
            slot[i] = next;
            next += 1;
        }
    }
    let mut order: Vec<usize> = (0..requests.len())
        .filter(|&i| !requests[i].dedicated)
        .collect();
    order.sort_by_key(|&i| (requests[i].live.first, i));
    // Per class: free slots, and (last use, slot) of the residents still alive.
    let mut free: HashMap<K, BTreeSet<usize>> = HashMap::new();
    let mut active: HashMap<K, Vec<(usize, usize)>> = HashMap::new();
    for i in order {
        let r = &requests[i];
        let alive = active.entry(r.class.clone()).or_default();
        let pool = free.entry(r.class.clone()).or_default();
        alive.retain(|&(last, s)| {
            let ended = last < r.live.first;
            if ended {
                pool.insert(s);
            }
            !ended
        });
        let s = pool.pop_first().unwrap_or_else(|| {
            next += 1;
            next - 1
        });
        alive.push((r.live.last, s));
        slot[i] = s;
    }
    slot
}

/// A buffer asking for arena bytes.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ArenaRequest {
    /// Bytes.
    pub size: u64,
    /// When it is alive.
    pub live: Interval,
    /// Keeps its range for the whole frame (exports, history).
    pub dedicated: bool,
}

/// Offset of each request and the arena size. Dedicated requests come first, back to back;
/// the others, in order of first use, take the lowest aligned offset that overlaps no
/// request alive at the same time.
pub(crate) fn assign_offsets(requests: &[ArenaRequest], alignment: u64) -> (Vec<u64>, u64) {
    let align = |x: u64| x.div_ceil(alignment) * alignment;
    let mut offsets = vec![0u64; requests.len()];
    let mut placed: Vec<(u64, u64, usize)> = Vec::new();
    let mut end = 0u64;
    for (i, r) in requests.iter().enumerate() {
        if r.dedicated {
            offsets[i] = align(end);
            end = offsets[i] + r.size;
            placed.push((offsets[i], end, i));
        }
    }
    let mut order: Vec<usize> = (0..requests.len())
        .filter(|&i| !requests[i].dedicated)
        .collect();
    order.sort_by_key(|&i| (requests[i].live.first, i));
    for i in order {
        let r = requests[i];
        let mut conflicts: Vec<(u64, u64)> = placed
            .iter()
            .filter(|&&(_, _, j)| requests[j].dedicated || requests[j].live.overlaps(&r.live))
            .map(|&(o, e, _)| (o, e))
            .collect();
        conflicts.sort_unstable();
        let mut offset = 0u64;
        for (o, e) in conflicts {
            if offset + r.size <= o {
                break;
            }
            if e > offset {
                offset = align(e);
            }
        }
        offsets[i] = offset;
        placed.push((offset, offset + r.size, i));
    }
    let size = placed.iter().map(|p| p.1).max().unwrap_or(0).max(end);
    (offsets, size)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn iv(first: usize, last: usize) -> Interval {
        Interval { first, last }
    }

    #[test]
    fn slots_are_reused_within_a_class_only() {
        let req = |class: u8, first, last, dedicated| SlotRequest {
            class,
            live: iv(first, last),
            dedicated,
        };
        let slots = assign_slots(&[
            req(0, 0, 1, false),
            req(0, 2, 3, false),
            req(1, 2, 3, false),
            req(0, 1, 2, false),
            req(0, 0, 3, true),
        ]);
        // The dedicated one first; [0,1] and [2,3] share; [1,2] overlaps both.
        assert_eq!(slots, vec![1, 1, 3, 2, 0]);
    }

    #[test]
    fn arena_offsets_reuse_bytes_of_dead_buffers() {
        let req = |size, first, last, dedicated| ArenaRequest {
            size,
            live: iv(first, last),
            dedicated,
        };
        let (offsets, size) = assign_offsets(
            &[
                req(100, 0, 1, false),
                req(300, 1, 2, false),
                req(50, 2, 3, false),
                req(8, 0, 0, true),
            ],
            256,
        );
        // Dedicated at 0; the first after it at 256; the second overlaps it in time (512);
        // the third overlaps only the second, so it reuses 256.
        assert_eq!(offsets, vec![256, 512, 256, 0]);
        assert_eq!(size, 812);
    }
}
