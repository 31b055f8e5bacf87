// First min/max tree level: one thread per node (x < R/2) of a slice (y). A node bounds the
// clearance 1 - depth of the eight depths that the 2x2 PCF footprints of its two samples
// gather, min rounded down and max rounded up to the next f16: perspective depth crowds
// below 1, where f16 steps are 2^-11 (a metre at 15 m with a 0.1 m near plane), while f16
// keeps 11 significant bits of the clearance. The PCF (`shadow_compare`) reads an opaque-white border
// (depth 1) outside the map where gather clamps to the edge, so a footprint reaching outside
// also counts depth 1. Rule: min_max_tree.rs, f16_bounds.rs.
#include "epipolar/common.wgsl"

@group(0) @binding(3) var slice_uv: texture_2d<f32>;
@group(0) @binding(4) var shadow_map: texture_depth_2d;
@group(0) @binding(5) var point_clamp: sampler;
@group(0) @binding(6) var min_max_tree_a: texture_storage_2d<r32uint, write>;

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

@compute @workgroup_size(64, 1)
fn min_max_init_main(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.x >= epipolar.tree.x / 2u || id.y >= epipolar.counts.x {
        return;
    }
    let s = textureLoad(slice_uv, vec2(id.y, 0u), 0);
    let uv0 = s.xy + s.zw * f32(2u * id.x);
    let uv1 = s.xy + s.zw * f32(2u * id.x + 1u);
    let a = textureGather(shadow_map, point_clamp, uv0);
    let b = textureGather(shadow_map, point_clamp, uv1);
    let lo4 = min(a, b);
    let hi4 = max(a, b);
    var lo = min(min(lo4.x, lo4.y), min(lo4.z, lo4.w));
    var hi = max(max(hi4.x, hi4.y), max(hi4.z, hi4.w));
    let size = f32(textureDimensions(shadow_map).x);
    if footprint_outside(uv0, size) || footprint_outside(uv1, size) {
        lo = min(lo, 1.0);
        hi = max(hi, 1.0);
    }
    textureStore(min_max_tree_a, id.xy, vec4(f16_round_down(1.0 - hi) | (f16_round_up(1.0 - lo) << 16u)));
}
