// The host's `history` block for the froxel grid's temporal reprojection (docs/methods.md).
struct FroxelHistory {
    // World -> clip of the previous frame's camera.
    prev_view_proj: mat4x4<f32>,
    // xyz the previous frame's eye, w = 1 when the previous frame's grid holds light (0 on the
    // first frame, when there is nothing to blend with)
    prev_position: vec4<f32>,
    // xyz the previous frame's unit view direction
    prev_forward: vec4<f32>,
    // xyz this frame's sample offset within each cell, in cells (within [-0.5, 0.5)); w the
    // frame's index in the jitter sequence
    jitter: vec4<f32>,
}
