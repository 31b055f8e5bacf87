//! Slice end points: where each epipolar line enters and leaves the screen (one texel per
//! slice, `rgba32float` = entry.xy, exit.xy in NDC).

use super::{EpipolarConfig, INVALID_NDC, MAX_LIGHT_NDC, MIN_SLICE_PIXELS};
use glam::{Vec2, Vec4};

/// One valid slice: its entry (the epipole, or where the line from it enters the screen) and
/// its exit after line rescaling.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SliceEnds {
    /// First sample, in NDC.
    pub entry: Vec2,
    /// Last sample, in NDC (may lie beyond the screen after rescaling).
    pub exit: Vec2,
}

impl SliceEnds {
    /// The `rgba32float` texel: entry.xy, exit.xy; invalid slices hold [`INVALID_NDC`].
    pub fn texel(ends: Option<SliceEnds>) -> [f32; 4] {
        match ends {
            Some(e) => [e.entry.x, e.entry.y, e.exit.x, e.exit.y],
            None => [INVALID_NDC; 4],
        }
    }

    /// Reads a texel back; entries of valid slices always lie on or inside the border.
    pub fn from_texel(t: [f32; 4]) -> Option<SliceEnds> {
        (t[0] > -2.0).then(|| SliceEnds {
            entry: Vec2::new(t[0], t[1]),
            exit: Vec2::new(t[2], t[3]),
        })
    }
}

/// The light's screen position (the epipole) from its camera clip-space position (w = 0 for a
/// directional light's direction towards the light). Behind the camera (w < 0) this is the
/// point where the shafts converge; near w = 0 it is clamped to [`MAX_LIGHT_NDC`].
pub fn light_screen_position(light_clip: Vec4) -> Vec2 {
    let xy = light_clip.truncate().truncate();
    let w = light_clip.w;
    let towards = if w < 0.0 { -xy } else { xy };
    if w.abs() * MAX_LIGHT_NDC < xy.length() {
        return towards.normalize_or_zero() * MAX_LIGHT_NDC;
    }
    if w == 0.0 {
        return Vec2::ZERO;
    }
    xy / w
}

/// Whether the epipole lies on or inside the border (then it is every slice's entry).
pub fn light_on_screen(light_ndc: Vec2, border: Vec2) -> bool {
    light_ndc.x.abs() <= border.x && light_ndc.y.abs() <= border.y
}

/// Exit of `slice` on the border: S/4 exits per side, evenly spaced, counter-clockwise from
/// the bottom-left corner, so slice S-1 ends just before slice 0's corner.
pub fn border_exit(slice: u32, slices: u32, border: Vec2) -> Vec2 {
    let per_side = slices / 4;
    let side = slice / per_side;
    let t = (slice % per_side) as f32 / per_side as f32;
    let corners = [
        Vec2::new(-border.x, -border.y),
        Vec2::new(border.x, -border.y),
        Vec2::new(border.x, border.y),
        Vec2::new(-border.x, border.y),
    ];
    let from = corners[side as usize % 4];
    let to = corners[(side as usize + 1) % 4];
    from * (1.0 - t) + to * t
}

/// Where the segment light -> exit enters the border rectangle, or `None` when it does not
/// cross the inside (a light off screen sees only part of the border).
pub fn border_entry(light: Vec2, exit: Vec2, border: Vec2) -> Option<Vec2> {
    if light_on_screen(light, border) {
        return Some(light);
    }
    let d = exit - light;
    let (mut t_in, mut t_out) = (0.0f32, 1.0f32);
    for axis in 0..2 {
        let (l, dd, b) = (light[axis], d[axis], border[axis]);
        if dd == 0.0 {
            if l.abs() > b {
                return None;
            }
            continue;
        }
        let (ta, tb) = ((-b - l) / dd, (b - l) / dd);
        t_in = t_in.max(ta.min(tb));
        t_out = t_out.min(ta.max(tb));
    }
    (t_in < t_out).then(|| light + d * t_in)
}

/// Line rescaling: extend the exit so that the N samples are about one pixel apart.
pub fn rescale_exit(entry: Vec2, exit: Vec2, config: &EpipolarConfig) -> Vec2 {
    let length_px = ((exit - entry) * config.pixels_per_ndc()).length();
    let scale = (config.samples as f32 / length_px).max(1.0);
    entry + (exit - entry) * scale
}

/// End points of one slice, `None` when the slice misses the screen.
pub fn slice_ends(slice: u32, light_ndc: Vec2, config: &EpipolarConfig) -> Option<SliceEnds> {
    let border = config.border();
    let exit = border_exit(slice, config.slices, border);
    let entry = border_entry(light_ndc, exit, border)?;
    let length_px = ((exit - entry) * config.pixels_per_ndc()).length();
    (length_px >= MIN_SLICE_PIXELS).then(|| SliceEnds {
        entry,
        exit: rescale_exit(entry, exit, config),
    })
}

/// End points of every slice (the whole S x 1 texture).
pub fn all_slice_ends(light_ndc: Vec2, config: &EpipolarConfig) -> Vec<Option<SliceEnds>> {
    (0..config.slices)
        .map(|s| slice_ends(s, light_ndc, config))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const CONFIG: crate::epipolar::EpipolarConfig = crate::epipolar::EpipolarConfig::SMALL;

    fn valid_count(light: Vec2) -> usize {
        all_slice_ends(light, &CONFIG).iter().flatten().count()
    }

    #[test]
    fn exits_go_round_the_shrunk_border_sixteen_per_side() {
        let b = CONFIG.border();
        assert_eq!(border_exit(0, 64, b), Vec2::new(-b.x, -b.y));
        assert_eq!(border_exit(16, 64, b), Vec2::new(b.x, -b.y));
        assert_eq!(border_exit(32, 64, b), Vec2::new(b.x, b.y));
        assert_eq!(border_exit(48, 64, b), Vec2::new(-b.x, b.y));
        // Halfway along the bottom side.
        assert_eq!(border_exit(8, 64, b), Vec2::new(0.0, -b.y));
        // Seam: slice 63 sits one spacing before slice 0 on the left side.
        let last = border_exit(63, 64, b);
        let spacing = 2.0 * b.y / 16.0;
        assert!(
            (last - Vec2::new(-b.x, -b.y + spacing)).length() < 1e-6,
            "{last}"
        );
    }

    #[test]
    fn light_on_screen_is_every_slices_entry_and_rescales_short_lines() {
        let light = Vec2::new(0.25, -0.1);
        let ends = all_slice_ends(light, &CONFIG);
        assert_eq!(ends.iter().flatten().count(), 64);
        for (s, e) in ends.iter().enumerate() {
            let e = e.unwrap();
            assert_eq!(e.entry, light);
            let border_exit = border_exit(s as u32, 64, CONFIG.border());
            let len_px = ((border_exit - light) * CONFIG.pixels_per_ndc()).length();
            let new_px = ((e.exit - light) * CONFIG.pixels_per_ndc()).length();
            // Lines shorter than N = 128 pixels grow to exactly N; longer ones keep their exit.
            let want = len_px.max(128.0);
            assert!(
                (new_px - want).abs() < 1e-3 * want,
                "slice {s}: {new_px} vs {want}"
            );
            // The exit stays on the ray from the entry through the border exit.
            let cross = (e.exit - light).perp_dot(border_exit - light);
            assert!(cross.abs() < 1e-4, "slice {s} bends: {cross}");
        }
    }

    #[test]
    fn light_on_just_inside_and_just_outside_the_border() {
        let bx = CONFIG.border().x;
        // On the border: every slice starts at the light; slice 24 (halfway up the right
        // side, y = 0) coincides with it and is dropped.
        let on = all_slice_ends(Vec2::new(bx, 0.0), &CONFIG);
        assert_eq!(on.iter().flatten().count(), 63);
        assert!(on[24].is_none());
        assert_eq!(on[25].unwrap().entry, Vec2::new(bx, 0.0));
        // Just inside: same.
        assert_eq!(valid_count(Vec2::new(bx - 1e-3, 0.0)), 64);
        // Just outside: the 17 exits on the right side (slices 16..=32, both corners included)
        // are reached only at the exit itself, so those slices have no length on screen.
        let out = all_slice_ends(Vec2::new(bx + 1e-3, 0.0), &CONFIG);
        assert_eq!(out.iter().flatten().count(), 64 - 17);
        for (s, e) in out.iter().enumerate().take(33).skip(16) {
            assert!(e.is_none(), "slice {s} should be culled");
        }
        let e = out[40].unwrap();
        assert!(
            (e.entry.x - bx).abs() < 1e-6,
            "enters at the right border: {}",
            e.entry
        );
    }

    #[test]
    fn far_off_screen_light_keeps_only_the_facing_sides() {
        // Far to the left and level: exits on the right side (and the two right corners) are
        // seen through the screen; the top and bottom sides are hit at grazing angles.
        let light = Vec2::new(-50.0, 0.0);
        let ends = all_slice_ends(light, &CONFIG);
        let b = CONFIG.border();
        for (s, e) in ends.iter().enumerate().take(33).skip(16) {
            let e = e.unwrap();
            assert!(
                (e.entry.x + b.x).abs() < 1e-5,
                "slice {s} enters at {}",
                e.entry
            );
        }
        // Exits on the left side face the light directly and are culled.
        for (s, e) in ends.iter().enumerate().skip(49) {
            assert!(e.is_none(), "slice {s}");
        }
    }

    #[test]
    fn light_near_w_zero_is_clamped_along_its_direction() {
        let p = light_screen_position(Vec4::new(3.0, 4.0, 0.5, 1e-9));
        assert!((p - Vec2::new(60.0, 80.0)).length() < 1e-3, "{p}");
        let exact = light_screen_position(Vec4::new(3.0, 4.0, 0.5, 0.0));
        assert!((exact - Vec2::new(60.0, 80.0)).length() < 1e-3, "{exact}");
        // Just behind the camera the direction flips.
        let behind = light_screen_position(Vec4::new(3.0, 4.0, 0.5, -1e-9));
        assert!(
            (behind - Vec2::new(-60.0, -80.0)).length() < 1e-3,
            "{behind}"
        );
        // Light at the camera centre: no direction at all, the epipole is the centre.
        assert_eq!(
            light_screen_position(Vec4::new(0.0, 0.0, 0.0, 0.0)),
            Vec2::ZERO
        );
        // An ordinary light divides.
        assert_eq!(
            light_screen_position(Vec4::new(1.0, -0.5, 0.3, 2.0)),
            Vec2::new(0.5, -0.25)
        );
    }

    #[test]
    fn light_behind_the_camera_projects_to_the_convergence_point() {
        // Clip (0.5, 0.2, _, -1): the shafts converge at (-0.5, -0.2), which is on screen.
        let p = light_screen_position(Vec4::new(0.5, 0.2, 0.9, -1.0));
        assert_eq!(p, Vec2::new(-0.5, -0.2));
        assert_eq!(valid_count(p), 64);
    }

    #[test]
    fn invalid_slices_round_trip_as_the_sentinel() {
        assert_eq!(SliceEnds::texel(None), [INVALID_NDC; 4]);
        assert_eq!(SliceEnds::from_texel([INVALID_NDC; 4]), None);
        let e = SliceEnds {
            entry: Vec2::new(-0.99, 0.2),
            exit: Vec2::new(3.0, -4.0),
        };
        assert_eq!(SliceEnds::from_texel(SliceEnds::texel(Some(e))), Some(e));
    }
}
