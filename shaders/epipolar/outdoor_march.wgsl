// The outdoor ray march (epipolar_outdoor.ron): each listed epipolar sample's ray through
// the atmosphere, stored as the part its inscattering is of the ray's coarse unshadowed
// inscattering (outdoor_knots.wgsl's unshadowed_total), its lit single scattering summed
// cascade by cascade along its slice's
// line in that cascade's map (slice_uv_cascades.wgsl), texel by texel or by the cascade's
// min/max tree (its slice's row in layer cascade - first), which skips runs of texels wholly lit
// or wholly shadowed as march_core.wgsl's walk does. A cascade the ray crosses in fewer
// than MIN_TREE_TEXELS texels is walked texel by texel: the tree would cost more than it
// skips. The fix-up marches listed pixels along their own rays' UV lines and composites
// them as unwarp_outdoor.wgsl does. The pass's define WALK picks the walk (0 the ray's own
// line: the fix-up; 1 the slice's texels; 2 the slice's tree), so that each entry point
// binds only what it reads.
#include "epipolar/common.wgsl"
#include "epipolar/min_max_node.wgsl"
#include "epipolar/slice_span.wgsl"
#include "epipolar/outdoor_knots.wgsl"
#include "epipolar/outdoor_cascades.wgsl"
#include "epipolar/outdoor_composite.wgsl"

@group(0) @binding(3) var<uniform> atmosphere: Atmosphere;
@group(0) @binding(4) var<uniform> sun: Sun;
@group(0) @binding(5) var transmittance_table: texture_2d<f32>;
@group(0) @binding(6) var linear_clamp: sampler;
@group(0) @binding(7) var<uniform> cascades: Cascades;
@group(0) @binding(8) var cascade_shadow: texture_depth_2d_array;
@group(0) @binding(9) var shadow_compare: sampler_comparison;
@group(0) @binding(10) var<storage, read> march_count: u32;
@group(0) @binding(11) var<storage, read> march_list: array<u32>;
@group(0) @binding(12) var coordinates: texture_2d<f32>;
@group(0) @binding(13) var epipolar_z: texture_2d<f32>;
#if WALK
@group(0) @binding(14) var slice_uv_cascades: texture_2d<f32>;
#endif
#if TREES
@group(0) @binding(15) var min_max_tree_b: texture_2d_array<u32>;
#endif
@group(0) @binding(16) var initial_inscatter: texture_storage_2d<rgba16float, write>;
@group(0) @binding(17) var<storage, read> fixup_count: u32;
@group(0) @binding(18) var<storage, read> fixup_list: array<u32>;
@group(0) @binding(19) var camera_z: texture_2d<f32>;
@group(0) @binding(20) var scene_radiance: texture_2d<f32>;
@group(0) @binding(21) var outdoor_scattered: texture_storage_2d<rgba16float, write>;
@group(0) @binding(22) var multiple_scattering_table: texture_2d<f32>;

const MIN_TREE_TEXELS: f32 = 16.0;

// One PCF sample per texel along the piece's own UV line (at most `max_steps`).
fn march_piece_texels(ray: OutdoorRay, c: u32, piece: CascadePiece, max_steps: u32) -> vec3<f32> {
    let size = f32(cascades.counts.z);
    let texels = max(abs(piece.uv_b.x - piece.uv_a.x), abs(piece.uv_b.y - piece.uv_a.y)) * size;
    let n = clamp(u32(ceil(texels)), 1u, max(max_steps, 1u));
    var prev = cumulative(ray, piece.t.x);
    var sum = vec3(0.0);
    for (var j = 0u; j < n; j++) {
        let tau = (f32(j) + 0.5) / f32(n);
        let v = cascade_pcf(c, mix(piece.uv_a, piece.uv_b, tau), mix(piece.depth.x, piece.depth.y, tau));
        let cur = cumulative(ray, mix(piece.t.x, piece.t.y, f32(j + 1u) / f32(n)));
        sum += (cur - prev) * v;
        prev = cur;
    }
    return sum;
}

#if WALK
fn line_span(piece: CascadePiece, c: u32, slice: u32) -> SliceSpan {
    let line = textureLoad(slice_uv_cascades, vec2(slice, c - cascades.counts.y), 0);
    return span_along(line, piece.uv_a, piece.uv_b);
}

// Ray distance (km) and light depth at line texel k (both linear in k: the map is
// orthographic).
fn span_t(piece: CascadePiece, span: SliceSpan, k: f32) -> f32 {
    return mix(piece.t.x, piece.t.y, clamp((k - span.k_a) / (span.k_b - span.k_a), 0.0, 1.0));
}

fn span_depth(piece: CascadePiece, span: SliceSpan, k: f32) -> f32 {
    return mix(piece.depth.x, piece.depth.y, (k - span.k_a) / (span.k_b - span.k_a));
}

fn span_visibility(c: u32, piece: CascadePiece, span: SliceSpan, k: i32) -> f32 {
    return cascade_pcf(c, span.origin + span.dir * f32(k), span_depth(piece, span, f32(k)));
}

// Texels [k, k + count) of the line stand for the ray's [k - 1/2, k + count - 1/2], the
// last section ending at the piece's end.
fn section_end(ray: OutdoorRay, piece: CascadePiece, span: SliceSpan, k: i32, count: i32) -> vec3<f32> {
    return cumulative(ray, span_t(piece, span, min(f32(k + count) - 0.5, span.k_b)));
}

fn walk_cascade(ray: OutdoorRay, c: u32, piece: CascadePiece, slice: u32) -> vec3<f32> {
    let span = line_span(piece, c, slice);
    if !span.valid {
        return march_piece_texels(ray, c, piece, 2u * cascades.counts.z);
    }
    let layer = c - cascades.counts.y;
    let r = i32(epipolar.tree.x);
    var levels = 0u;
#if TREES
    if span.k_b - span.k_a >= MIN_TREE_TEXELS {
        levels = firstTrailingBit(max(epipolar.tree.y, 2u));
    }
#endif
    let last = i32(floor(span.k_b + 0.5));
    var k = i32(floor(span.k_a + 0.5));
    var level = walk_level(k, last, r, levels);
    var prev = cumulative(ray, piece.t.x);
    var sum = vec3(0.0);
    for (var guard = 0u; k <= last && guard < 2u * u32(r) + 64u; guard++) {
        var v = -1.0;
#if TREES
        for (; level > 0u; level--) {
            let node = tree_node(level, k >> level, slice, layer);
            let c0 = 1.0 - span_depth(piece, span, f32(k));
            let c1 = 1.0 - span_depth(piece, span, f32(k + (1i << level) - 1));
            if min(c0, c1) > node.y {
                v = 1.0;
                break;
            }
            if max(c0, c1) < node.x {
                v = 0.0;
                break;
            }
        }
#endif
        if level == 0u {
            v = span_visibility(c, piece, span, k);
        }
        let count = 1i << level;
        let cur = section_end(ray, piece, span, k, count);
        sum += (cur - prev) * v;
        prev = cur;
        k += count;
        level = walk_level(k, last, r, levels);
    }
    return sum;
}

#if TREES
fn tree_node(level: u32, index: i32, slice: u32, layer: u32) -> vec2<f32> {
    let offset = i32(level_offset(epipolar.tree.x, level));
    let texel = vec2(offset + index, i32(slice));
    return unpack2x16float(textureLoad(min_max_tree_b, texel, layer, 0).x);
}
#endif
#else
// The fix-up: the ray's own texels in every cascade.
fn walk_cascade(ray: OutdoorRay, c: u32, piece: CascadePiece, slice: u32) -> vec3<f32> {
    return march_piece_texels(ray, c, piece, 2u * cascades.counts.z);
}
#endif

// The ray's lit single scattering: every cascade from the first marched one by `walk`
// (walk_cascade), the rest of the ray past the
// last cascade unshadowed.
fn shadowed_scattering(ray: OutdoorRay, slice: u32) -> vec3<f32> {
    let first = cascades.counts.y;
    var sum = vec3(0.0);
    var covered = 0.0;
    for (var c = first; c < cascades.counts.x; c++) {
        let piece = cascade_piece(ray, c, c == first, knots_reach);
        if !piece.valid {
            continue;
        }
        // What falls between cascades' pieces (a box clipped short) counts as lit.
        sum += cumulative(ray, piece.t.x) - cumulative(ray, covered);
        sum += walk_cascade(ray, c, piece, slice);
        covered = max(covered, piece.t.y);
    }
    return sum + cumulative(ray, knots_reach) - cumulative(ray, covered);
}

// How far along the ray (km) the cascades reach: the last one's far view depth.
fn cascades_reach(ray: OutdoorRay) -> f32 {
    let along = max(dot(ray.dir, camera.forward.xyz), 1.0e-6);
    return cascades.ranges[cascades.counts.x - 1u].y / along * atmosphere.origin.w;
}

fn march_sample(index: u32) {
    let n = epipolar.counts.y;
    let texel = vec2(index % n, index / n);
    let ray = outdoor_ray(textureLoad(coordinates, texel, 0).xy, textureLoad(epipolar_z, texel, 0).x);
    let totals = build_knots(ray, cascades_reach(ray));
    let sum = shadowed_scattering(ray, texel.y) + totals.tail + totals.multiple;
    // As a part of the coarse unshadowed value: smooth along the slice where that is not.
    let fraction = lit_fraction(sum, unshadowed_total(ray, COARSE_STEPS));
    textureStore(initial_inscatter, texel, vec4(fraction, 1.0));
}

@compute @workgroup_size(64)
fn ray_march_outdoor_main(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.x < march_count {
        march_sample(march_list[id.x]);
    }
}

// A listed pixel the unwarp could not filter: its own ray, composited.
@compute @workgroup_size(64)
fn fixup_outdoor_main(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.x >= fixup_count {
        return;
    }
    let w = u32(camera.screen.x);
    let pixel = vec2(fixup_list[id.x] % w, fixup_list[id.x] / w);
    let ndc = (vec2<f32>(pixel) + vec2(0.5)) * camera.screen.zw * vec2(2.0, -2.0) + vec2(-1.0, 1.0);
    let ray = outdoor_ray(ndc, textureLoad(camera_z, pixel, 0).x);
    let totals = build_knots(ray, cascades_reach(ray));
    let inscatter = shadowed_scattering(ray, 0u) + totals.tail + totals.multiple;
    let surface = textureLoad(scene_radiance, pixel, 0);
    let radiance = composite_outdoor(ray, surface.rgb, inscatter, totals.transmittance);
    textureStore(outdoor_scattered, pixel, vec4(radiance, surface.w));
}
