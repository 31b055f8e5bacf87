//! The `history` uniform block of temporally reprojected methods (the froxel grid): the
//! previous frame's camera, so each cell finds where its centre was, and this frame's sample
//! offset from a low-discrepancy sequence, so successive frames sample different points of
//! every cell.

use bytemuck::{Pod, Zeroable};
use epigraph_scene::uniforms::CameraUniform;
use glam::{Mat4, Vec4};

/// Frames in the jitter sequence before it repeats.
pub const JITTER_PERIOD: u32 = 16;

/// WGSL `FroxelHistory` (shaders/froxel/history.wgsl).
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub struct HistoryUniform {
    /// World -> clip of the previous frame's camera.
    pub prev_view_proj: Mat4,
    /// xyz the previous frame's eye; w = 1 when a previous frame exists.
    pub prev_position: Vec4,
    /// xyz the previous frame's unit view direction.
    pub prev_forward: Vec4,
    /// xyz this frame's offset within a cell (in cells, within [-0.5, 0.5)); w its index in
    /// the sequence.
    pub jitter: Vec4,
}

/// What the driver keeps between frames to fill [`HistoryUniform`].
#[derive(Debug, Clone, Default)]
pub(crate) struct FrameHistory {
    /// The camera of the last frame run, if any since the plan was (re)built.
    previous: Option<CameraUniform>,
    /// Frames run since then.
    frame: u32,
}

impl FrameHistory {
    /// The block for a frame seen through `camera`, and the state after it.
    pub fn next(&mut self, camera: &CameraUniform) -> HistoryUniform {
        let index = self.frame % JITTER_PERIOD;
        let (prev, valid) = match &self.previous {
            Some(p) => (p, 1.0),
            None => (camera, 0.0),
        };
        let block = HistoryUniform {
            prev_view_proj: prev.view_proj,
            prev_position: prev.position.truncate().extend(valid),
            prev_forward: prev.forward,
            jitter: jitter(index).extend(index as f32),
        };
        self.previous = Some(*camera);
        self.frame += 1;
        block
    }
}

/// Offset `index` of the sequence: 0 for the first frame (which then equals an unjittered
/// one), then Halton points centred on the cell: base 2 along the depth slices (16 frames
/// stratify a slice evenly), bases 3 and 5 across and down, which the injection uses only
/// with `froxel.jitter_xy`.
pub fn jitter(index: u32) -> glam::Vec3 {
    if index == 0 {
        return glam::Vec3::ZERO;
    }
    glam::Vec3::new(halton(index, 3), halton(index, 5), halton(index, 2)) - 0.5
}

/// The radical inverse of `index` in `base`: the Halton sequence's point in [0, 1).
fn halton(mut index: u32, base: u32) -> f32 {
    let (mut value, mut scale) = (0.0f64, 1.0f64);
    while index > 0 {
        scale /= f64::from(base);
        value += f64::from(index % base) * scale;
        index /= base;
    }
    value as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn halton_points_are_the_radical_inverses() {
        assert_eq!(
            (1..=4).map(|i| halton(i, 2)).collect::<Vec<_>>(),
            [0.5, 0.25, 0.75, 0.125]
        );
        assert!((halton(5, 3) - 7.0 / 9.0).abs() < 1e-7);
    }

    #[test]
    fn the_first_frame_has_no_history_and_no_offset() {
        let mut h = FrameHistory::default();
        let camera = CameraUniform::zeroed();
        let first = h.next(&camera);
        assert_eq!((first.prev_position.w, first.jitter), (0.0, Vec4::ZERO));
        let second = h.next(&camera);
        assert_eq!(second.prev_position.w, 1.0);
        let expected = Vec4::new(1.0 / 3.0 - 0.5, -0.3, 0.0, 1.0);
        assert!((second.jitter - expected).abs().max_element() < 1e-6);
        assert_eq!(jitter(2).z, -0.25);
        let offsets: Vec<glam::Vec3> = (0..JITTER_PERIOD).map(jitter).collect();
        assert!(offsets
            .iter()
            .all(|o| o.abs().max_element() <= 0.5 && o.min_element() >= -0.5));
    }
}
