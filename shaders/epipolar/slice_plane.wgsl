// The plane of an epipolar slice, which holds the camera, the direction towards the light
// and the direction to the slice's exit, and its line across the light's projection plane
// (normal `axis`, the direction the light points or travels): the direction along which the
// slice's rays cross the shadow map (slice_uv.wgsl, slice_uv_cascades.wgsl).

const DEGENERATE: f32 = 1.0e-6;

struct SlicePlane {
    valid: bool,
    normal: vec3<f32>,
    // Oriented so that moving along a slice ray away from the epipole moves along +line.
    line: vec3<f32>,
}

fn view_direction(ndc: vec2<f32>) -> vec3<f32> {
    let p = camera.inv_view_proj * vec4(ndc, 0.5, 1.0);
    return normalize(p.xyz / p.w - camera.position.xyz);
}

fn slice_plane(ends: vec4<f32>, to_light: vec3<f32>, axis: vec3<f32>) -> SlicePlane {
    var plane = SlicePlane(false, vec3(0.0), vec3(0.0));
    let plane_normal = cross(view_direction(ends.zw), to_light);
    if length(plane_normal) < DEGENERATE {
        return plane;
    }
    plane.normal = normalize(plane_normal);
    let line = cross(plane.normal, axis);
    if length(line) < DEGENERATE {
        return plane;
    }
    plane.valid = true;
    plane.line = normalize(line);
    return plane;
}
