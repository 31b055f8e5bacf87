// Reading the sky-view table in a direction, and the view ray's transmittance from the
// transmittance table: the sky and the dome passes share them. Needs `camera`,
// `atmosphere`, `sun`, `transmittance_table`, `sky_view_table` (texture_2d<f32>) and
// `linear_clamp`.
#include "atmosphere/transmittance_lookup.wgsl"
#include "atmosphere/view.wgsl"

fn sky_view_radiance(eye: Eye, dir: vec3<f32>) -> vec3<f32> {
    let uv = sky_view_uv(eye, dir, textureDimensions(sky_view_table));
    return textureSampleLevel(sky_view_table, linear_clamp, uv, 0.0).rgb;
}

// Transmittance from the camera to distance d along `dir` (clamped to the atmosphere's
// span; a camera in space starts where the ray enters), from the transmittance table.
fn view_transmittance_table(eye: Eye, dir: vec3<f32>, d: f32) -> vec3<f32> {
    let b = eye.r * clamp(dot(dir, eye.up), -1.0, 1.0);
    let span = atmosphere_span(eye.h, eye.r, b);
    if span.y <= span.x || d <= span.x {
        return vec3(1.0);
    }
    var h = eye.h;
    var r = eye.r;
    var b0 = b;
    if span.x > 0.0 {
        // Enter at the top: r = top, r mu = b + t0.
        r = top_radius();
        h = r - ground_radius();
        b0 = b + span.x;
    }
    if d >= span.y && span.z == 0.0 {
        // Through to the top: one look-up.
        return transmittance_to_top(h, r, b0);
    }
    return transmittance_along(h, r, b0, min(d, span.y) - span.x);
}
