// Conservative f16 bounds of a min/max tree node: rounding down a node's min and up its max
// keeps every depth it bounds inside the packed pair (min_max_init.wgsl and its cascaded
// form min_max_init_cascades.wgsl).
const F16_MAX: f32 = 65504.0;

fn f16_bits(v: f32) -> u32 {
    return pack2x16float(vec2(v, 0.0)) & 0xFFFFu;
}

// The largest f16 not above v, whichever way pack2x16float rounds.
fn f16_round_down(v: f32) -> u32 {
    let c = clamp(v, -F16_MAX, F16_MAX);
    let h = f16_bits(c);
    if unpack2x16float(h).x <= c {
        return h;
    }
    if h == 0u {
        return 0x8001u;
    }
    if (h & 0x8000u) != 0u {
        return h + 1u;
    }
    return h - 1u;
}

// The smallest f16 not below v.
fn f16_round_up(v: f32) -> u32 {
    let c = clamp(v, -F16_MAX, F16_MAX);
    let h = f16_bits(c);
    if unpack2x16float(h).x >= c {
        return h;
    }
    if h == 0x8000u {
        return 1u;
    }
    if (h & 0x8000u) == 0u {
        return h + 1u;
    }
    return h - 1u;
}

// Whether the 2x2 footprint at uv reaches past the map's edge.
fn footprint_outside(uv: vec2<f32>, size: f32) -> bool {
    let t0 = floor(uv * size - vec2(0.5));
    return any(t0 < vec2(0.0)) || any(t0 + vec2(1.0) > vec2(size - 1.0));
}

// The packed node of two footprints' gathered depths a and b: clearance 1 - depth, min
// rounded down (low half) and max rounded up (high half); a footprint past the map's edge
// also counts the border's depth 1.
fn node_bounds(a: vec4<f32>, b: vec4<f32>, outside: bool) -> u32 {
    let lo4 = min(a, b);
    let hi4 = max(a, b);
    var lo = min(min(lo4.x, lo4.y), min(lo4.z, lo4.w));
    var hi = max(max(hi4.x, hi4.y), max(hi4.z, hi4.w));
    if outside {
        lo = min(lo, 1.0);
        hi = max(hi, 1.0);
    }
    return f16_round_down(1.0 - hi) | (f16_round_up(1.0 - lo) << 16u);
}
