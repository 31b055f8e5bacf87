//! The sampling parameters every epipolar stage shares.

use super::EpipolarError;
use glam::Vec2;

/// Largest `initial_step` a refine workgroup holds (its flag words cover step + 1 samples).
pub const MAX_INITIAL_STEP: u32 = 256;

/// Screen and epipolar sampling parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EpipolarConfig {
    /// Screen width in pixels.
    pub width: u32,
    /// Screen height in pixels.
    pub height: u32,
    /// Number of epipolar slices S (a multiple of 4).
    pub slices: u32,
    /// Samples per slice N.
    pub samples: u32,
    /// Samples between initial ray-marching samples.
    pub initial_step: u32,
    /// How much denser initial samples are near the epipole.
    pub epipole_density: u32,
    /// Relative camera-z difference above which neighbouring samples break: |z0 - z1| over
    /// the nearer of the two.
    pub refine_threshold: f32,
    /// Relative difference of neighbours' unshadowed inscattering above which they break,
    /// per channel over the larger, where refinement goes by inscattering (the graph's
    /// `refine_criterion` 1).
    pub inscatter_threshold: f32,
}

impl EpipolarConfig {
    /// Checks every parameter against what the kernels can hold.
    pub fn validate(&self) -> Result<(), EpipolarError> {
        if self.slices == 0 || !self.slices.is_multiple_of(4) {
            return Err(EpipolarError::SliceCount {
                slices: self.slices,
            });
        }
        if !(2..=65536).contains(&self.samples) {
            return Err(EpipolarError::SampleCount {
                samples: self.samples,
            });
        }
        if self.width < 2 || self.height < 2 {
            return Err(EpipolarError::ScreenSize {
                width: self.width,
                height: self.height,
            });
        }
        if !(1..=MAX_INITIAL_STEP).contains(&self.initial_step) {
            return Err(EpipolarError::InitialStep {
                step: self.initial_step,
                max: MAX_INITIAL_STEP,
            });
        }
        if self.epipole_density == 0 {
            return Err(EpipolarError::EpipoleDensity);
        }
        Ok(())
    }

    /// Half extent of the rectangle of outermost pixel centres: (1 - 1/W, 1 - 1/H).
    pub fn border(&self) -> Vec2 {
        Vec2::new(
            1.0 - 1.0 / self.width as f32,
            1.0 - 1.0 / self.height as f32,
        )
    }

    /// Pixels per NDC unit along x and y.
    pub fn pixels_per_ndc(&self) -> Vec2 {
        Vec2::new(self.width as f32 * 0.5, self.height as f32 * 0.5)
    }

    /// Number of refine segments per slice (intervals of `initial_step` samples).
    pub fn segments(&self) -> u32 {
        (self.samples - 1).div_ceil(self.initial_step)
    }

    /// Refine workgroups per slice: the segments, a thread each, 64 to a group.
    pub fn refine_groups(&self) -> u32 {
        self.segments().div_ceil(64)
    }
}

impl EpipolarConfig {
    /// A small configuration for checks on a software device: 256 x 144, 64 slices of 128
    /// samples, every 16th sample marched.
    pub const SMALL: EpipolarConfig = EpipolarConfig {
        width: 256,
        height: 144,
        slices: 64,
        samples: 128,
        initial_step: 16,
        epipole_density: 4,
        refine_threshold: 0.05,
        inscatter_threshold: 0.03,
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    fn base() -> EpipolarConfig {
        EpipolarConfig::SMALL
    }

    #[test]
    fn rejects_slice_counts_that_do_not_split_into_four_sides() {
        let c = EpipolarConfig {
            slices: 30,
            ..base()
        };
        assert_eq!(c.validate(), Err(EpipolarError::SliceCount { slices: 30 }));
        let msg = c.validate().unwrap_err().to_string();
        assert!(msg.contains("slices = 30"), "{msg}");
    }

    #[test]
    fn rejects_sample_counts_beyond_sixteen_bit_sources() {
        let c = EpipolarConfig {
            samples: 65537,
            ..base()
        };
        assert_eq!(
            c.validate(),
            Err(EpipolarError::SampleCount { samples: 65537 })
        );
        assert_eq!(base().validate(), Ok(()));
    }

    #[test]
    fn border_is_the_outermost_pixel_centres() {
        let b = base().border();
        assert_eq!(b, Vec2::new(1.0 - 1.0 / 256.0, 1.0 - 1.0 / 144.0));
        // 127 full segments of 16 plus none left over: ceil(127 / 16) = 8.
        assert_eq!(base().segments(), 8);
    }
}
