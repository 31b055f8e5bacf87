//! Interpolation along a slice (`shaders/epipolar/interpolate.wgsl`): a sample between its
//! two ray-marching sources blends them by its position, and near a point or spot light it
//! blends r times the inscattering, r the screen distance to the epipole, because there the
//! inscattering falls off as 1 / h (h: the view ray's distance to the light), close to 1 / r.

/// Smallest epipole distance used, in pixels (the sample at the epipole itself is marched).
pub const MIN_FALLOFF_PIXELS: f32 = 0.5;

/// The distance the blend is weighted by: the epipole distance in pixels (at least
/// [`MIN_FALLOFF_PIXELS`]) for a positional light, 1 for a directional one.
pub fn falloff_distance(epipole_pixels: f32, positional: bool) -> f32 {
    if positional {
        epipole_pixels.max(MIN_FALLOFF_PIXELS)
    } else {
        1.0
    }
}

/// One source: its inscattering and its falloff distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Source {
    /// Index of the ray-marching sample along the slice.
    pub index: u32,
    /// Its inscattering (one channel).
    pub value: f32,
    /// Its [`falloff_distance`].
    pub r: f32,
}

/// The value at sample `i` (falloff distance `r`) between `left` and `right`.
pub fn interpolate(i: u32, r: f32, left: Source, right: Source) -> f32 {
    let w = if right.index > left.index {
        (i - left.index) as f32 / (right.index - left.index) as f32
    } else {
        0.0
    };
    (left.value * (left.r * (1.0 - w)) + right.value * (right.r * w)) / r
}

#[cfg(test)]
mod tests {
    use super::*;

    fn source(index: u32, value: f32, r: f32) -> Source {
        Source { index, value, r }
    }

    #[test]
    fn a_one_over_r_falloff_is_reproduced_exactly() {
        // Samples one pixel apart from an epipole 3 pixels before sample 0.
        let f = |i: u32| 1.0 / (i as f32 + 3.0);
        let (l, r) = (source(0, f(0), 3.0), source(16, f(16), 19.0));
        for i in 0..=16 {
            let got = interpolate(i, i as f32 + 3.0, l, r);
            assert!((got - f(i)).abs() < 1e-7, "{i}: {got} vs {}", f(i));
        }
        // Plain linear interpolation of the same sources is 2.12 times too bright half-way.
        let linear = interpolate(8, 1.0, source(0, f(0), 1.0), source(16, f(16), 1.0));
        assert!((linear / f(8) - 2.1228).abs() < 1e-3, "{}", linear / f(8));
    }

    #[test]
    fn directional_lights_interpolate_linearly_and_sources_copy_themselves() {
        let d = falloff_distance(40.0, false);
        assert_eq!(d, 1.0);
        assert_eq!(interpolate(4, d, source(0, 2.0, d), source(8, 4.0, d)), 3.0);
        assert_eq!(
            interpolate(5, 7.0, source(5, 2.5, 7.0), source(5, 2.5, 7.0)),
            2.5
        );
        assert_eq!(falloff_distance(0.1, true), MIN_FALLOFF_PIXELS);
    }
}
