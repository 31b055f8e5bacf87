// Slice end points: one thread per slice writes entry.xy, exit.xy (NDC) after line rescaling,
// or INVALID_NDC when the slice misses the screen. Rule: end_points.rs.
#include "epipolar/common.wgsl"

@group(0) @binding(3) var slice_end_points: texture_storage_2d<rgba32float, write>;

// S/4 exits per side, counter-clockwise from the bottom-left corner.
fn border_exit(slice: u32, slices: u32, border: vec2<f32>) -> vec2<f32> {
    let per_side = slices / 4u;
    let side = slice / per_side;
    let t = f32(slice % per_side) / f32(per_side);
    var corners = array<vec2<f32>, 4>(
        vec2(-border.x, -border.y),
        vec2(border.x, -border.y),
        vec2(border.x, border.y),
        vec2(-border.x, border.y),
    );
    let from_corner = corners[side % 4u];
    let to_corner = corners[(side + 1u) % 4u];
    return from_corner * (1.0 - t) + to_corner * t;
}

// Entry of the segment light -> exit into the border rectangle; w = 0 when it misses.
fn border_entry(light_ndc: vec2<f32>, exit: vec2<f32>, border: vec2<f32>) -> vec3<f32> {
    if light_on_screen(light_ndc, border) {
        return vec3(light_ndc, 1.0);
    }
    let d = exit - light_ndc;
    var t_in = 0.0;
    var t_out = 1.0;
    for (var axis = 0u; axis < 2u; axis++) {
        let l = light_ndc[axis];
        let dd = d[axis];
        let b = border[axis];
        if dd == 0.0 {
            if abs(l) > b {
                return vec3(0.0);
            }
            continue;
        }
        let ta = (-b - l) / dd;
        let tb = (b - l) / dd;
        t_in = max(t_in, min(ta, tb));
        t_out = min(t_out, max(ta, tb));
    }
    if t_in < t_out {
        return vec3(light_ndc + d * t_in, 1.0);
    }
    return vec3(0.0);
}

@compute @workgroup_size(64)
fn slice_end_points_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let slices = epipolar.counts.x;
    if id.x >= slices {
        return;
    }
    let border = screen_border();
    let light_ndc = light_screen_position(light_clip());
    let exit = border_exit(id.x, slices, border);
    let entry = border_entry(light_ndc, exit, border);
    var texel = vec4(INVALID_NDC);
    let length_px = length((exit - entry.xy) * pixels_per_ndc());
    if entry.z != 0.0 && length_px >= MIN_SLICE_PIXELS {
        // Line rescaling: about one sample per pixel.
        let scale = max(f32(epipolar.counts.y) / length_px, 1.0);
        texel = vec4(entry.xy, entry.xy + (exit - entry.xy) * scale);
    }
    textureStore(slice_end_points, vec2(id.x, 0u), texel);
}
