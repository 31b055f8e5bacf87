//! Unwarp geometry and weights, as `unwarp.wgsl` uses them: a pixel's epipolar line runs
//! from the epipole through the pixel to the border; where it meets the border gives a
//! continuous slice index between two slices (wrapping at the seam), and the 2x2
//! neighbourhood is weighted bilinearly times (T / max(|dz|, T))^4.

use glam::Vec2;

/// Continuous slice index in [0, S) of a point on the border: the inverse of
/// [`super::end_points::border_exit`].
pub fn border_slice(p: Vec2, border: Vec2, slices: u32) -> f32 {
    let q = p / border;
    let (side, u) = if q.y.abs() >= q.x.abs() {
        if q.y < 0.0 {
            (0.0, (q.x + 1.0) * 0.5)
        } else {
            (2.0, (1.0 - q.x) * 0.5)
        }
    } else if q.x > 0.0 {
        (1.0, (q.y + 1.0) * 0.5)
    } else {
        (3.0, (1.0 - q.y) * 0.5)
    };
    let s = (side + u.clamp(0.0, 1.0)) * (slices / 4) as f32;
    s.rem_euclid(slices as f32)
}

/// Far crossing of the ray from the epipole through `p` with the border.
pub fn exit_through(epipole: Vec2, p: Vec2, border: Vec2) -> Vec2 {
    let d = p - epipole;
    let mut t_out = f32::INFINITY;
    for axis in 0..2 {
        if d[axis] != 0.0 {
            let ta = (-border[axis] - epipole[axis]) / d[axis];
            let tb = (border[axis] - epipole[axis]) / d[axis];
            t_out = t_out.min(ta.max(tb));
        }
    }
    epipole + d * t_out
}

/// The two slices a pixel lies between and the weight of the second.
pub fn neighbour_slices(slice_f: f32, slices: u32) -> (u32, u32, f32) {
    let s0 = slice_f.floor() as u32 % slices;
    (s0, (s0 + 1) % slices, slice_f.fract())
}

/// Depth weight of an epipolar sample `dz` away from the pixel's camera z.
pub fn depth_weight(dz: f32, threshold: f32) -> f32 {
    (threshold / dz.abs().max(threshold)).powi(4)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::epipolar::end_points::border_exit;

    const BORDER: Vec2 = Vec2::new(1.0 - 1.0 / 256.0, 1.0 - 1.0 / 144.0);

    #[test]
    fn border_slice_inverts_the_exit_placement() {
        for s in 0..64 {
            let exit = border_exit(s, 64, BORDER);
            let back = border_slice(exit, BORDER, 64);
            // Slice 0's corner may come back as 0 or (just under) 64.
            let err = (back - s as f32).abs().min((back - s as f32 - 64.0).abs());
            assert!(err < 1e-4, "slice {s} came back as {back}");
        }
    }

    #[test]
    fn pixels_just_before_the_seam_blend_the_last_and_first_slices() {
        // On the left side, a quarter spacing above the bottom-left corner (slice 0).
        let spacing = 2.0 * BORDER.y / 16.0;
        let p = Vec2::new(-BORDER.x, -BORDER.y + 0.25 * spacing);
        let slice_f = border_slice(p, BORDER, 64);
        assert!((slice_f - 63.75).abs() < 1e-3, "{slice_f}");
        let (a, b, w) = neighbour_slices(slice_f, 64);
        assert_eq!((a, b), (63, 0));
        assert!((w - 0.75).abs() < 1e-3, "{w}");
    }

    #[test]
    fn a_pixel_on_a_slice_line_maps_to_that_slice() {
        let epipole = Vec2::new(0.3, -0.2);
        let exit = border_exit(21, 64, BORDER);
        let p = epipole + (exit - epipole) * 0.37;
        let found = exit_through(epipole, p, BORDER);
        assert!((found - exit).length() < 1e-5, "{found} vs {exit}");
        assert!((border_slice(found, BORDER, 64) - 21.0).abs() < 1e-3);
        // An epipole off screen: the far crossing, not the entry.
        let far = Vec2::new(-3.0, 0.1);
        let exit = border_exit(24, 64, BORDER);
        let p = far + (exit - far) * 0.8;
        assert!((exit_through(far, p, BORDER) - exit).length() < 1e-5);
    }

    #[test]
    fn depth_weight_falls_off_with_the_fourth_power() {
        assert_eq!(depth_weight(0.0, 0.5), 1.0);
        assert_eq!(depth_weight(0.4, 0.5), 1.0);
        assert_eq!(depth_weight(-1.0, 0.5), 1.0 / 16.0);
        assert_eq!(depth_weight(1.0e30, 0.5), 0.0);
    }
}
