//! Refinement of sample locations: which samples are ray marched and from which two each
//! other sample is interpolated (N x S `r32uint`, left index in the low 16 bits, right in the
//! high 16). Stated directly here; the kernel finds the same sources with bit scans.

use super::{EpipolarConfig, INVALID_Z};

/// The refinement rule's parameters for one slice.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RefineRule {
    /// Samples between initial ray-marching samples.
    pub initial_step: u32,
    /// Initial samples are this many times denser near the epipole: in the first
    /// `epipole_density` segments when the slice starts at the epipole, and in every segment
    /// whose first sample lies within `epipole_density * initial_step` pixels of it.
    pub epipole_density: u32,
    /// Relative camera-z difference above which two neighbours break.
    pub threshold: f32,
    /// Whether the light is on screen (so every slice starts at the epipole).
    pub light_on_screen: bool,
    /// Screen distance from the epipole to sample 0, in pixels.
    pub epipole_px: f32,
    /// Screen distance between neighbouring samples, in pixels.
    pub sample_px: f32,
}

impl RefineRule {
    /// The rule for a configuration and a light position, for a slice whose sample 0 lies
    /// `epipole_px` from the epipole with samples `sample_px` apart.
    pub fn new(
        config: &EpipolarConfig,
        light_on_screen: bool,
        epipole_px: f32,
        sample_px: f32,
    ) -> Self {
        RefineRule {
            initial_step: config.initial_step,
            epipole_density: config.epipole_density,
            threshold: config.refine_threshold,
            light_on_screen,
            epipole_px,
            sample_px,
        }
    }

    /// Whether segment `segment` lies near the epipole, where the inscattering of a light
    /// just off screen climbs as steeply as round one on screen.
    pub fn near_epipole(&self, segment: u32) -> bool {
        let first = self.epipole_px + (segment * self.initial_step) as f32 * self.sample_px;
        first < (self.epipole_density * self.initial_step) as f32
    }

    /// Spacing of initial samples inside segment `segment`.
    pub fn local_step(&self, segment: u32) -> u32 {
        let starts_dense = self.light_on_screen && segment < self.epipole_density;
        if starts_dense || self.near_epipole(segment) {
            (self.initial_step / self.epipole_density).max(1)
        } else {
            self.initial_step
        }
    }

    /// Whether sample `i` of `n` is an initial ray-marching sample (the last always is).
    pub fn is_initial(&self, i: u32, n: u32) -> bool {
        let segment = i / self.initial_step;
        i == n - 1 || (i % self.initial_step).is_multiple_of(self.local_step(segment))
    }
}

/// Whether two neighbouring samples break: a depth jump above `threshold` times the nearer
/// camera z (relative, so that a scene scaled by any factor breaks at the same samples), or an
/// invalid sample on either side.
pub fn breaks(z0: f32, z1: f32, threshold: f32) -> bool {
    z0 == INVALID_Z || z1 == INVALID_Z || (z0 - z1).abs() > threshold * z0.min(z1)
}

/// Packs an interpolation source as the kernel stores it.
pub fn pack_source(left: u32, right: u32) -> u32 {
    left | (right << 16)
}

/// Unpacks an interpolation source into (left, right).
pub fn unpack_source(packed: u32) -> (u32, u32) {
    (packed & 0xFFFF, packed >> 16)
}

/// Which samples of one slice are ray marched: initial ones and both sides of every break.
pub fn ray_march_samples(z: &[f32], rule: &RefineRule) -> Vec<bool> {
    let n = z.len() as u32;
    let mut marched: Vec<bool> = (0..n).map(|i| rule.is_initial(i, n)).collect();
    for j in 1..z.len() {
        if breaks(z[j - 1], z[j], rule.threshold) {
            marched[j - 1] = true;
            marched[j] = true;
        }
    }
    marched
}

/// Interpolation sources of one slice: the nearest ray-marching samples at or left of and at
/// or right of each sample (a ray-marching sample is its own source).
pub fn interpolation_sources(z: &[f32], rule: &RefineRule) -> Vec<(u32, u32)> {
    let marched = ray_march_samples(z, rule);
    let n = marched.len();
    let mut left = vec![0u32; n];
    let mut last = 0;
    for i in 0..n {
        if marched[i] {
            last = i as u32;
        }
        left[i] = last;
    }
    let mut out = vec![(0, 0); n];
    let mut next = n as u32 - 1;
    for i in (0..n).rev() {
        if marched[i] {
            next = i as u32;
        }
        out[i] = (left[i], next);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const RULE: RefineRule = RefineRule {
        initial_step: 16,
        epipole_density: 4,
        threshold: 0.5,
        light_on_screen: false,
        epipole_px: 1000.0,
        sample_px: 1.0,
    };

    #[test]
    fn flat_depth_interpolates_between_initial_samples() {
        let z = vec![3.0; 50];
        let src = interpolation_sources(&z, &RULE);
        assert_eq!(src[0], (0, 0));
        assert_eq!(src[5], (0, 16));
        assert_eq!(src[16], (16, 16));
        assert_eq!(src[47], (32, 48));
        // The last sample (49) is always marched, one past the last full step.
        assert_eq!(src[48], (48, 48));
        assert_eq!(src[49], (49, 49));
        assert_eq!(
            ray_march_samples(&z, &RULE).iter().filter(|m| **m).count(),
            5
        );
    }

    #[test]
    fn a_break_marches_both_sides() {
        let mut z = vec![1.0; 64];
        z[21..].iter_mut().for_each(|v| *v = 5.0);
        let src = interpolation_sources(&z, &RULE);
        assert_eq!(src[18], (16, 20));
        assert_eq!(src[20], (20, 20));
        assert_eq!(src[21], (21, 21));
        assert_eq!(src[22], (21, 32));
    }

    #[test]
    fn a_jump_equal_to_the_threshold_does_not_break() {
        let mut z = vec![1.0; 32];
        z[9..].iter_mut().for_each(|v| *v = 1.5);
        assert_eq!(interpolation_sources(&z, &RULE)[9], (0, 16));
        z[9..].iter_mut().for_each(|v| *v = 1.5001);
        assert_eq!(interpolation_sources(&z, &RULE)[9], (9, 9));
    }

    #[test]
    fn invalid_neighbours_always_break() {
        // Samples 0..=9 valid, the rest off screen (same z would not break otherwise).
        let mut z = vec![2.0; 40];
        z[10..].iter_mut().for_each(|v| *v = INVALID_Z);
        let src = interpolation_sources(&z, &RULE);
        assert_eq!(src[5], (0, 9));
        assert_eq!(src[9], (9, 9));
        // Every pair of invalid samples breaks too: all of them are their own source.
        assert!((10..40).all(|i| src[i] == (i as u32, i as u32)));
    }

    #[test]
    fn initial_samples_are_denser_near_the_epipole() {
        let rule = RefineRule {
            light_on_screen: true,
            ..RULE
        };
        let z = vec![1.0; 100];
        let marched = ray_march_samples(&z, &rule);
        let idx: Vec<usize> = (0..100).filter(|i| marched[*i]).collect();
        // Every 4 samples over the first 4 segments (0..64), then every 16, then the last.
        let mut want: Vec<usize> = (0..64).step_by(4).collect();
        want.extend([64, 80, 96, 99]);
        assert_eq!(idx, want);
        assert_eq!(interpolation_sources(&z, &rule)[70], (64, 80));
    }

    #[test]
    fn a_slice_entering_near_an_off_screen_light_starts_dense() {
        // Sample 0 is 20 pixels from the epipole: segments starting at 20, 36 and 52 pixels
        // lie within 4 x 16 of it, the one at 68 does not.
        let rule = RefineRule {
            epipole_px: 20.0,
            ..RULE
        };
        let marched = ray_march_samples(&vec![1.0; 100], &rule);
        let idx: Vec<usize> = (0..100).filter(|i| marched[*i]).collect();
        let mut want: Vec<usize> = (0..48).step_by(4).collect();
        want.extend([48, 64, 80, 96, 99]);
        assert_eq!(idx, want);
        // Two pixels per sample: only the segments at 20 and 52 pixels.
        let rule = RefineRule {
            sample_px: 2.0,
            ..rule
        };
        assert_eq!((rule.local_step(1), rule.local_step(2)), (4, 16));
    }

    #[test]
    fn sources_pack_into_two_sixteen_bit_halves() {
        assert_eq!(pack_source(3, 65535), 0xFFFF_0003);
        assert_eq!(unpack_source(0xFFFF_0003), (3, 65535));
    }
}
