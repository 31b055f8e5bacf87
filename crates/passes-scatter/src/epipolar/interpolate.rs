//! Interpolation along a slice (`shaders/epipolar/interpolate.wgsl`) and the unwarp's
//! filtering are done in the lit ratio: the marched inscattering over the ray's unshadowed
//! inscattering (`unshadowed.wgsl`), the fraction of the unshadowed light that reaches the
//! ray. Near a point or spot light the inscattering falls off as 1 / h (h: the ray's distance
//! to the light) and across a cone's edge it jumps to zero, while the ratio stays smooth
//! wherever nothing casts a shadow; the pixel multiplies the filtered ratio back by its own
//! exact unshadowed value, so an unshadowed pixel is exact and one outside the cone is dark.
//! The texture holds the shadowed fraction 1 - ratio: f16 keeps it to 2^-11 of itself, where
//! a ratio just under 1 would lose 2^-11 absolute.

/// Largest lit ratio kept: f16 storage of the marched value and the cone's two clippings
/// (UV circle, quadric) may put it slightly above 1.
pub const MAX_LIT_RATIO: f32 = 1.0 + 1.0 / 256.0;

/// A sample's shadowed fraction per channel and whether it is defined (its ray sees some
/// unshadowed light; alpha in the texture).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LitRatio {
    /// 1 - marched / unshadowed inscattering, per channel.
    pub shadowed: [f32; 3],
    /// False where every channel's unshadowed inscattering is zero.
    pub defined: bool,
}

/// The shadowed fraction of a ray-marching sample: 1 - `marched` / `unshadowed` per channel,
/// the ratio clamped to [0, [`MAX_LIT_RATIO`]], zero in a channel without unshadowed light.
pub fn lit_ratio(marched: [f32; 3], unshadowed: [f32; 3]) -> LitRatio {
    let shadowed = std::array::from_fn(|c| {
        if unshadowed[c] > 0.0 {
            1.0 - (marched[c] / unshadowed[c].max(1e-30)).clamp(0.0, MAX_LIT_RATIO)
        } else {
            0.0
        }
    });
    LitRatio {
        shadowed,
        defined: unshadowed.iter().any(|&u| u > 0.0),
    }
}

/// The fraction at sample `i` between its sources at `left` and `right`: linear in the sample
/// index; a source without a defined ratio gives way to the other.
pub fn interpolate(i: u32, left: (u32, LitRatio), right: (u32, LitRatio)) -> LitRatio {
    let ((l, a), (r, b)) = (left, right);
    if !a.defined || r <= l {
        return if a.defined { a } else { b };
    }
    if !b.defined {
        return a;
    }
    let w = (i - l) as f32 / (r - l) as f32;
    LitRatio {
        shadowed: std::array::from_fn(|c| a.shadowed[c] * (1.0 - w) + b.shadowed[c] * w),
        defined: true,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lit(v: f32) -> LitRatio {
        LitRatio {
            shadowed: [1.0 - v; 3],
            defined: true,
        }
    }

    #[test]
    fn an_unshadowed_one_over_r_falloff_comes_back_exactly() {
        // Samples one pixel apart from an epipole 3 pixels before sample 0: the marched
        // value equals the unshadowed one at both sources, so every ratio is 1 and the pixel
        // gets its own unshadowed value, where a linear blend of the values is 2.12 times
        // too bright half-way.
        let f = |i: u32| 1.0 / (i as f32 + 3.0);
        let l = lit_ratio([f(0); 3], [f(0); 3]);
        let r = lit_ratio([f(16); 3], [f(16); 3]);
        for i in 0..=16 {
            let got = (1.0 - interpolate(i, (0, l), (16, r)).shadowed[0]) * f(i);
            assert!((got - f(i)).abs() < 1e-7, "{i}: {got} vs {}", f(i));
        }
        let linear = 0.5 * (f(0) + f(16));
        assert!((linear / f(8) - 2.1228).abs() < 1e-3, "{}", linear / f(8));
    }

    #[test]
    fn samples_outside_the_cone_give_way_and_ratios_blend_linearly() {
        let outside = lit_ratio([0.0; 3], [0.0; 3]);
        assert!(!outside.defined);
        assert_eq!(interpolate(3, (0, outside), (8, lit(0.5))), lit(0.5));
        assert_eq!(interpolate(3, (0, lit(0.25)), (8, outside)), lit(0.25));
        assert!(!interpolate(3, (0, outside), (8, outside)).defined);
        assert_eq!(interpolate(2, (0, lit(0.0)), (8, lit(1.0))), lit(0.25));
        assert_eq!(interpolate(5, (5, lit(0.75)), (5, lit(0.75))), lit(0.75));
        // Overshoot from f16 rounding is clamped; a channel without light is zero.
        let r = lit_ratio([2.5, 0.3, 0.0], [2.0, 0.6, 0.0]);
        assert_eq!(r.shadowed, [1.0 - MAX_LIT_RATIO, 0.5, 0.0]);
        assert!(r.defined);
    }
}
