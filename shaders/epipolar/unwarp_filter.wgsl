// The unwarp's bilateral neighbourhood (unwarp.wgsl, unwarp_outdoor.wgsl): a pixel's
// epipolar line (through the epipole and the pixel), the two slices either side of it, its
// position along each and the 2x2 samples around it with bilinear weights times
// (T / max(|dz|, T))^4, T the bilateral threshold times the pixel's own camera z (a relative
// depth, the same at any scene scale). The including shader declares `camera_z`,
// `slice_end_points` and `epipolar_z`.

// Continuous slice index of a point on the border (exits run counter-clockwise from the
// bottom-left corner, S/4 per side), in [0, S).
fn border_slice(p: vec2<f32>, border: vec2<f32>, slices: u32) -> f32 {
    let q = p / border;
    var side = 0.0;
    var u = 0.0;
    if abs(q.y) >= abs(q.x) {
        if q.y < 0.0 {
            side = 0.0;
            u = (q.x + 1.0) * 0.5;
        } else {
            side = 2.0;
            u = (1.0 - q.x) * 0.5;
        }
    } else if q.x > 0.0 {
        side = 1.0;
        u = (q.y + 1.0) * 0.5;
    } else {
        side = 3.0;
        u = (1.0 - q.y) * 0.5;
    }
    let s = (side + clamp(u, 0.0, 1.0)) * f32(slices / 4u);
    return s - f32(slices) * floor(s / f32(slices));
}

// Far crossing of the ray from the epipole through p with the border.
fn border_exit_through(epipole: vec2<f32>, p: vec2<f32>, border: vec2<f32>) -> vec2<f32> {
    let d = p - epipole;
    var t_out = 1.0e30;
    for (var axis = 0u; axis < 2u; axis++) {
        if d[axis] != 0.0 {
            let ta = (-border[axis] - epipole[axis]) / d[axis];
            let tb = (border[axis] - epipole[axis]) / d[axis];
            t_out = min(t_out, max(ta, tb));
        }
    }
    return epipole + d * t_out;
}

// A pixel's NDC position, camera z, the epipole and its four neighbouring samples with
// their weights (0 for a slice that is not valid).
struct Neighbours {
    p: vec2<f32>,
    z: f32,
    epipole: vec2<f32>,
    texels: array<vec2<u32>, 4>,
    weights: array<f32, 4>,
}

fn neighbours(id: vec2<u32>) -> Neighbours {
    let slices = epipolar.counts.x;
    let n = epipolar.counts.y;
    let border = screen_border();
    var near: Neighbours;
    near.p = (vec2<f32>(id.xy) + vec2(0.5)) * camera.screen.zw * vec2(2.0, -2.0) + vec2(-1.0, 1.0);
    near.z = textureLoad(camera_z, id.xy, 0).x;
    near.epipole = light_screen_position(light_clip());
    var slice_f = 0.0;
    if distance(near.p, near.epipole) > 0.0 {
        slice_f = border_slice(border_exit_through(near.epipole, near.p, border), border, slices);
    }
    let s0 = u32(floor(slice_f)) % slices;
    let fs = fract(slice_f);
    let threshold = epipolar.thresholds.y * near.z;
    for (var j = 0u; j < 2u; j++) {
        let slice = (s0 + j) % slices;
        let ends = textureLoad(slice_end_points, vec2(slice, 0u), 0);
        let d = ends.zw - ends.xy;
        let t = clamp(dot(near.p - ends.xy, d) / max(dot(d, d), 1.0e-12), 0.0, 1.0);
        let sample_f = t * f32(n - 1u);
        let i0 = min(u32(floor(sample_f)), n - 2u);
        let fi = sample_f - f32(i0);
        let w_slice = select(select(1.0 - fs, fs, j == 1u), 0.0, !slice_valid(ends));
        for (var i = 0u; i < 2u; i++) {
            let texel = vec2(i0 + i, slice);
            let dz = abs(near.z - textureLoad(epipolar_z, texel, 0).x);
            let w_depth = pow(threshold / max(dz, threshold), 4.0);
            near.texels[2u * j + i] = texel;
            near.weights[2u * j + i] = w_slice * select(1.0 - fi, fi, i == 1u) * w_depth;
        }
    }
    return near;
}
