//! Ray-march sample marking: a compacted list of the valid samples that are their own
//! interpolation source (u32 = slice * N + sample), its length (`march_count`) and the
//! indirect dispatch arguments (`march_args`).

use super::refine::unpack_source;
use super::INVALID_Z;

/// Threads per ray-march workgroup; the marking kernel counts groups in these units.
pub const MARCH_GROUP_SIZE: u32 = 64;

/// The indirect dispatch arguments for a list length, as the kernel leaves them in the
/// 16-byte `march_args` buffer: (groups x, 1, 1, 0).
pub fn dispatch_args(count: u32) -> [u32; 4] {
    [count.div_ceil(MARCH_GROUP_SIZE), 1, 1, 0]
}

/// Every valid self-sourced sample, in slice-major order (the kernel's order is arbitrary,
/// so compare sorted).
pub fn work_list(sources: &[u32], z: &[f32]) -> Vec<u32> {
    (0..sources.len() as u32)
        .filter(|&k| {
            let (left, right) = unpack_source(sources[k as usize]);
            z[k as usize] != INVALID_Z && left == right
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::epipolar::refine::{interpolation_sources, pack_source, RefineRule};

    #[test]
    fn lists_only_valid_self_sourced_samples_across_slices() {
        let rule = RefineRule {
            initial_step: 8,
            epipole_density: 1,
            threshold: 0.5,
            light_on_screen: false,
            epipole_px: 1000.0,
            sample_px: 1.0,
        };
        // Slice 0: flat, 20 samples -> 0, 8, 16, 19. Slice 1: samples 12.. invalid.
        let mut z = vec![1.0f32; 40];
        z[32..].iter_mut().for_each(|v| *v = INVALID_Z);
        let mut sources = interpolation_sources(&z[..20], &rule);
        sources.extend(interpolation_sources(&z[20..], &rule));
        let packed: Vec<u32> = sources.iter().map(|(l, r)| pack_source(*l, *r)).collect();
        let list = work_list(&packed, &z);
        assert_eq!(list, vec![0, 8, 16, 19, 20, 28, 31]);
        assert_eq!(dispatch_args(list.len() as u32), [1, 1, 1, 0]);
    }

    #[test]
    fn group_count_rounds_up() {
        assert_eq!(dispatch_args(0), [0, 1, 1, 0]);
        assert_eq!(dispatch_args(64), [1, 1, 1, 0]);
        assert_eq!(dispatch_args(65), [2, 1, 1, 0]);
    }
}
