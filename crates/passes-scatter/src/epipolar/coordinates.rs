//! The coordinate texture (N x S, `rg32float`: each sample's NDC position) and the epipolar
//! camera z (N x S, `r32float`), with invalid samples marked by the sentinels.

use super::end_points::SliceEnds;
use super::{EpipolarConfig, EpipolarError, INVALID_NDC, INVALID_Z};
use glam::Vec2;

/// Position of sample `i` of `n`: the first is exactly the entry, the last exactly the exit.
pub fn sample_position(ends: &SliceEnds, i: u32, n: u32) -> Vec2 {
    let t = i as f32 / (n - 1) as f32;
    ends.entry * (1.0 - t) + ends.exit * t
}

/// Whether an NDC position lies on the screen.
pub fn on_screen(p: Vec2) -> bool {
    p.x.abs() <= 1.0 && p.y.abs() <= 1.0
}

/// Camera z at an NDC position (row 0 on top): the nearest of the four pixel centres around
/// it, clamped at the edges. On a surface the depth between pixel centres lies within theirs,
/// so a sample's ray ends at or before the surface it looks at instead of running past it into
/// the shadowed medium behind (which would darken the shadowed fraction its neighbours
/// borrow); at a depth edge it takes the front side's depth, never one in between.
pub fn camera_z_at(camera_z: &[f32], width: u32, height: u32, p: Vec2) -> f32 {
    let x = ((p.x * 0.5 + 0.5) * width as f32 - 0.5).floor() as i64;
    let y = ((0.5 - p.y * 0.5) * height as f32 - 0.5).floor() as i64;
    let at = |x: i64, y: i64| {
        let xi = x.clamp(0, width as i64 - 1) as usize;
        let yi = y.clamp(0, height as i64 - 1) as usize;
        camera_z[yi * width as usize + xi]
    };
    at(x, y)
        .min(at(x + 1, y))
        .min(at(x, y + 1).min(at(x + 1, y + 1)))
}

/// The two N x S textures, row-major by slice.
#[derive(Debug, Clone, PartialEq)]
pub struct EpipolarSamples {
    /// Screen position per sample; [`INVALID_NDC`] where invalid.
    pub coords: Vec<Vec2>,
    /// Camera z per sample; [`INVALID_Z`] where invalid.
    pub z: Vec<f32>,
}

impl EpipolarSamples {
    /// Whether sample `i` of slice `s` is valid.
    pub fn valid(&self, slice: u32, i: u32, samples: u32) -> bool {
        self.z[(slice * samples + i) as usize] != INVALID_Z
    }
}

/// Places every slice's samples and reads camera z there; samples off screen and all samples
/// of invalid slices are marked invalid.
pub fn epipolar_samples(
    ends: &[Option<SliceEnds>],
    camera_z: &[f32],
    config: &EpipolarConfig,
) -> Result<EpipolarSamples, EpipolarError> {
    let pixels = (config.width * config.height) as usize;
    if camera_z.len() != pixels {
        return Err(EpipolarError::Length {
            what: "camera z",
            got: camera_z.len(),
            expected: pixels,
        });
    }
    if ends.len() != config.slices as usize {
        return Err(EpipolarError::Length {
            what: "slice end points",
            got: ends.len(),
            expected: config.slices as usize,
        });
    }
    let n = config.samples;
    let mut out = EpipolarSamples {
        coords: Vec::with_capacity((n * config.slices) as usize),
        z: Vec::with_capacity((n * config.slices) as usize),
    };
    for slice in ends {
        for i in 0..n {
            let p = slice
                .map(|e| sample_position(&e, i, n))
                .filter(|p| on_screen(*p));
            match p {
                Some(p) => {
                    out.coords.push(p);
                    out.z
                        .push(camera_z_at(camera_z, config.width, config.height, p));
                }
                None => {
                    out.coords.push(Vec2::splat(INVALID_NDC));
                    out.z.push(INVALID_Z);
                }
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::epipolar::end_points::all_slice_ends;

    const CONFIG: EpipolarConfig = EpipolarConfig {
        width: 32,
        height: 16,
        slices: 16,
        samples: 40,
        initial_step: 8,
        epipole_density: 2,
        refine_threshold: 0.05,
        inscatter_threshold: 0.03,
    };

    /// Camera z that grows by one per pixel column.
    fn ramp() -> Vec<f32> {
        (0..16).flat_map(|_| (0..32).map(|x| x as f32)).collect()
    }

    #[test]
    fn first_and_last_samples_land_exactly_on_entry_and_exit() {
        let ends = SliceEnds {
            entry: Vec2::new(0.1234567, -0.7654321),
            exit: Vec2::new(-3.3333333, 2.7182817),
        };
        assert_eq!(sample_position(&ends, 0, 77), ends.entry);
        assert_eq!(sample_position(&ends, 76, 77), ends.exit);
        let mid = sample_position(&ends, 38, 77);
        assert!((mid - (ends.entry + ends.exit) * 0.5).length() < 1e-6);
    }

    #[test]
    fn camera_z_is_the_nearest_of_the_four_pixel_centres_around() {
        let z = ramp();
        // Column 3's centre is at x = 3.5 / 16 - 1.
        let c3 = 3.5 / 16.0 - 1.0;
        assert_eq!(camera_z_at(&z, 32, 16, Vec2::new(c3, 0.0)), 3.0);
        assert_eq!(camera_z_at(&z, 32, 16, Vec2::new(c3 - 0.0001, 0.3)), 2.0);
        assert_eq!(camera_z_at(&z, 32, 16, Vec2::new(c3 + 0.0624, 0.3)), 3.0);
        assert_eq!(camera_z_at(&z, 32, 16, Vec2::new(c3 + 0.0626, 0.3)), 4.0);
        // Clamped at the edges.
        assert_eq!(camera_z_at(&z, 32, 16, Vec2::new(-1.0, 0.0)), 0.0);
        assert_eq!(camera_z_at(&z, 32, 16, Vec2::new(1.0, 0.0)), 31.0);
    }

    #[test]
    fn camera_z_on_a_plane_never_runs_past_it() {
        // A floor seen at a slant: 1 / z is affine in screen position on any plane.
        let (w, h) = (32u32, 16u32);
        let inv_z = |x: f32, y: f32| 0.02 + 0.01 * x + 0.03 * y;
        let z: Vec<f32> = (0..h)
            .flat_map(|y| (0..w).map(move |x| 1.0 / inv_z(x as f32 + 0.5, y as f32 + 0.5)))
            .collect();
        let mut below = 0;
        for i in 0..400 {
            let (fx, fy) = ((i % 20) as f32 / 20.0, (i / 20) as f32 / 20.0);
            let p = Vec2::new(fx * 1.8 - 0.9, 0.9 - fy * 1.8);
            let (x, y) = ((p.x * 0.5 + 0.5) * w as f32, (0.5 - p.y * 0.5) * h as f32);
            let exact = 1.0 / inv_z(x, y);
            let got = camera_z_at(&z, w, h, p);
            assert!(got <= exact * (1.0 + 1e-6), "{p}: {got} past {exact}");
            below += usize::from(got < exact * 0.999);
        }
        // It is the nearest corner, not the exact depth, almost everywhere.
        assert!(below > 300, "{below}");
    }

    #[test]
    fn samples_beyond_the_screen_are_invalid() {
        // Light at the centre: slice 0 heads for the bottom-left corner 17.22 px away and is
        // rescaled to 40 px, reaching x = -2.2504; samples 0..=17 stay on screen.
        let ends = all_slice_ends(Vec2::ZERO, &CONFIG);
        let s = epipolar_samples(&ends, &ramp(), &CONFIG).unwrap();
        let valid: Vec<u32> = (0..40).filter(|i| s.valid(0, *i, 40)).collect();
        assert_eq!(valid, (0..=17).collect::<Vec<u32>>());
        assert_eq!(s.coords[18], Vec2::splat(INVALID_NDC));
        assert_eq!(s.z[18], INVALID_Z);
        // Sample 17 sits at x = -2.2504 * 17 / 39 = -0.98093, in pixel column 0.
        let p = s.coords[17];
        assert!((p.x + 0.98093).abs() < 1e-4, "{p}");
        assert_eq!(s.z[17], 0.0);
    }

    #[test]
    fn invalid_slices_have_only_invalid_samples() {
        // Light just right of the screen: the right side's slices are culled.
        let ends = all_slice_ends(Vec2::new(1.5, 0.0), &CONFIG);
        let culled: Vec<u32> = (0..16).filter(|s| ends[*s as usize].is_none()).collect();
        assert_eq!(culled, vec![4, 5, 6, 7, 8]);
        let s = epipolar_samples(&ends, &ramp(), &CONFIG).unwrap();
        for slice in culled {
            assert!((0..40).all(|i| !s.valid(slice, i, 40)));
        }
    }

    #[test]
    fn wrong_camera_z_size_is_an_error() {
        let ends = all_slice_ends(Vec2::ZERO, &CONFIG);
        let err = epipolar_samples(&ends, &[0.0; 10], &CONFIG).unwrap_err();
        assert_eq!(err.to_string(), "camera z has 10 elements, expected 512");
    }
}
