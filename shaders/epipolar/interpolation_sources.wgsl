// A sample's two interpolation sources along its slice (refine.wgsl packs them) and its
// weight between them (interpolate.wgsl, interpolate_outdoor.wgsl). The including shader
// declares `interpolation_source` and `epipolar_z`.

// A sample's two interpolation sources and its weight between them; `valid` false for an
// invalid sample (stored as zero).
struct Sources {
    valid: bool,
    left: u32,
    right: u32,
    w: f32,
}

fn sources(id: vec2<u32>) -> Sources {
    var s = Sources(false, 0u, 0u, 0.0);
    if !sample_valid(textureLoad(epipolar_z, id, 0).x) {
        return s;
    }
    let packed = textureLoad(interpolation_source, id, 0).x;
    s = Sources(true, packed & 0xFFFFu, packed >> 16u, 0.0);
    if s.right > s.left {
        s.w = f32(id.x - s.left) / f32(s.right - s.left);
    }
    return s;
}
