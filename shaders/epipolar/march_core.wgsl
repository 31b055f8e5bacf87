// The ray-march core of ray_march.wgsl and its permutations (ray marching samples and the
// fix-up pass): the view ray of a sample, its part inside the light's frustum (and spot cone)
// in shadow-map space with perspective-correct interpolation, PCF visibility, the plain march
// (one shadow-map texel per step; epipolar samples step their slice's texels, the fix-up the
// ray's own) and the min/max tree traversal over the same slice texels.
//
// Each including file defines the light-specific pieces, so that every entry point binds
// only what its variant reads:
//   fn to_infinity(ray: ViewRay, s: f32) -> vec3<f32>   integral from s to infinity (unscaled)
//   fn light_factor(ray: ViewRay) -> vec3<f32>          factor applied once per sample
//   fn shaft_color(uv: vec2<f32>) -> vec3<f32>          stained-glass colour (1 without)
//   fn use_own_ray()                                     the fix-up's value is its pixel's alone
//   const SKIP_LIT: bool                                 whether lit tree nodes may be skipped
#include "epipolar/common.wgsl"
#include "common/medium.wgsl"
#include "epipolar/cone_interval.wgsl"
#include "epipolar/min_max_node.wgsl"
#include "epipolar/slice_span.wgsl"

@group(0) @binding(3) var<uniform> medium: Medium;
@group(0) @binding(4) var shadow_map: texture_depth_2d;
@group(0) @binding(5) var shadow_compare: sampler_comparison;
@group(0) @binding(6) var linear_clamp: sampler;
@group(0) @binding(7) var point_light_table: texture_2d<f32>;
@group(0) @binding(8) var light_color: texture_2d<f32>;
@group(0) @binding(9) var<storage, read> march_count: u32;
@group(0) @binding(10) var<storage, read> march_list: array<u32>;
@group(0) @binding(11) var coordinates: texture_2d<f32>;
@group(0) @binding(12) var epipolar_z: texture_2d<f32>;
@group(0) @binding(13) var slice_uv: texture_2d<f32>;
@group(0) @binding(15) var min_max_tree_b: texture_2d<u32>;
@group(0) @binding(16) var initial_inscatter: texture_storage_2d<rgba16float, write>;
@group(0) @binding(17) var<storage, read> fixup_count: u32;
@group(0) @binding(18) var<storage, read> fixup_list: array<u32>;
@group(0) @binding(19) var camera_z: texture_2d<f32>;
@group(0) @binding(20) var scene_radiance: texture_2d<f32>;
@group(0) @binding(21) var scattered: texture_storage_2d<rgba16float, write>;
@group(0) @binding(22) var interpolation_source: texture_2d<u32>;

// True only in the copy of the shaders the work-counting test compiles
// (tests/tree_walk_work.rs): samples then store their march's loop iterations in red.
const COUNT_ITERATIONS: bool = false;
var<private> iterations: u32 = 0u;
// Of those, PCF samples at the finest level and descents (tree walk only).
var<private> pcf_samples: u32 = 0u;
var<private> descents: u32 = 0u;

// The part of the ray inside the light's frustum (and cone): ray distances, shadow-map UV,
// light NDC depth and 1 / w at both ends.
struct LightSegment {
    valid: bool,
    s: vec2<f32>,
    uv_a: vec2<f32>,
    uv_b: vec2<f32>,
    depth: vec2<f32>,
    inv_w: vec2<f32>,
}

// Radius of the spot cone's footprint in shadow-map UV (the cone at unit distance).
fn cone_radius_uv() -> f32 {
    let a = light.direction.xyz;
    var side = cross(a, vec3(0.0, 1.0, 0.0));
    if length(side) < 1.0e-3 {
        side = cross(a, vec3(1.0, 0.0, 0.0));
    }
    let cos_half = light.direction.w;
    let tan_half = sqrt(max(1.0 - cos_half * cos_half, 0.0)) / cos_half;
    let centre = light.position.xyz + a;
    let c0 = light.view_proj * vec4(centre, 1.0);
    let c1 = light.view_proj * vec4(centre + normalize(side) * tan_half, 1.0);
    return length((c1.xy / c1.w - c0.xy / c0.w) * 0.5);
}

fn clip_uv(c: vec4<f32>) -> vec2<f32> {
    let n = c.xy / c.w;
    return vec2(n.x * 0.5 + 0.5, 0.5 - n.y * 0.5);
}

// Clips the ray against the light frustum in clip space (linear in s), then a spot light's
// ray against its cone's circle in UV (linear in UV, converted back perspective-correctly).
fn light_segment(ray: ViewRay) -> LightSegment {
    var seg: LightSegment;
    seg.valid = false;
    let c0 = light.view_proj * vec4(ray.origin, 1.0);
    let c1 = light.view_proj * vec4(ray.origin + ray.dir * ray.length, 1.0);
    var u = vec2(0.0, 1.0);
    let f0 = array<f32, 6>(c0.w + c0.x, c0.w - c0.x, c0.w + c0.y, c0.w - c0.y, c0.z, c0.w - c0.z);
    let f1 = array<f32, 6>(c1.w + c1.x, c1.w - c1.x, c1.w + c1.y, c1.w - c1.y, c1.z, c1.w - c1.z);
    for (var i = 0u; i < 6u; i++) {
        let a = f0[i];
        let b = f1[i];
        if a < 0.0 && b < 0.0 {
            return seg;
        }
        if a < 0.0 {
            u.x = max(u.x, a / (a - b));
        } else if b < 0.0 {
            u.y = min(u.y, a / (a - b));
        }
    }
    if u.x >= u.y {
        return seg;
    }
    var ca = mix(c0, c1, u.x);
    var cb = mix(c0, c1, u.y);
    if light.kind.x == LIGHT_SPOT {
        // Circle round (0.5, 0.5) along the UV line uv_a + tau (uv_b - uv_a).
        let pa = clip_uv(ca) - vec2(0.5);
        let d = clip_uv(cb) - clip_uv(ca);
        let r = cone_radius_uv();
        let qa = dot(d, d);
        let qb = dot(pa, d);
        let disc = qb * qb - qa * (dot(pa, pa) - r * r);
        if disc <= 0.0 || qa == 0.0 {
            return seg;
        }
        let root = sqrt(disc);
        let tau = clamp(vec2(-qb - root, -qb + root) / qa, vec2(0.0), vec2(1.0));
        if tau.x >= tau.y {
            return seg;
        }
        // UV-linear tau -> clip-linear lambda.
        let lambda = tau * ca.w / (cb.w * (vec2(1.0) - tau) + ca.w * tau);
        let u_span = u.y - u.x;
        u = vec2(u.x + u_span * lambda.x, u.x + u_span * lambda.y);
        ca = mix(c0, c1, u.x);
        cb = mix(c0, c1, u.y);
    }
    seg.valid = true;
    seg.s = u * ray.length;
    seg.uv_a = clip_uv(ca);
    seg.uv_b = clip_uv(cb);
    seg.depth = vec2(ca.z / ca.w, cb.z / cb.w);
    seg.inv_w = vec2(1.0 / ca.w, 1.0 / cb.w);
    return seg;
}

// Ray distance at UV-linear parameter tau (perspective correct).
fn distance_at(seg: LightSegment, tau: f32) -> f32 {
    let num = mix(seg.s.x * seg.inv_w.x, seg.s.y * seg.inv_w.y, tau);
    let den = mix(seg.inv_w.x, seg.inv_w.y, tau);
    return num / den;
}

fn pcf(uv: vec2<f32>, depth: f32) -> f32 {
    return textureSampleCompareLevel(shadow_map, shadow_compare, uv, depth);
}

// F(a) - F(b) over [a, b] when it is not empty.
fn lit_part(ray: ViewRay, a: f32, b: f32) -> vec3<f32> {
    if b <= a {
        return vec3(0.0);
    }
    return to_infinity(ray, a) - to_infinity(ray, b);
}

// Lit parts outside the light's frustum, where the shadow map says nothing: all of the ray
// for point and directional lights, the rest of the cone for a spot light.
fn outside_part(ray: ViewRay, seg: LightSegment) -> vec3<f32> {
    var lit = vec2(0.0, ray.length);
    if light.kind.x == LIGHT_SPOT {
        lit = cone_interval(ray);
    }
    if !seg.valid {
        return lit_part(ray, lit.x, lit.y);
    }
    return lit_part(ray, lit.x, min(seg.s.x, lit.y)) + lit_part(ray, max(seg.s.y, lit.x), lit.y);
}

// One PCF sample per shadow-map texel along the segment, at most max_steps.
fn march_plain(ray: ViewRay, seg: LightSegment, max_steps: u32) -> vec3<f32> {
    let texels = max(abs(seg.uv_b.x - seg.uv_a.x), abs(seg.uv_b.y - seg.uv_a.y)) * light.radiance.w;
    let n = clamp(u32(ceil(texels)), 1u, max(max_steps, 1u));
    var prev = to_infinity(ray, seg.s.x);
    var sum = vec3(0.0);
    for (var j = 0u; j < n; j++) {
        iterations++;
        // Visibility at the step's midpoint.
        let tau = (f32(j) + 0.5) / f32(n);
        let uv = mix(seg.uv_a, seg.uv_b, tau);
        let v = pcf(uv, mix(seg.depth.x, seg.depth.y, tau)) * shaft_color(uv);
        let cur = to_infinity(ray, distance_at(seg, f32(j + 1u) / f32(n)));
        sum += (prev - cur) * v;
        prev = cur;
    }
    return sum;
}

// (min, max) clearance 1 - depth of tree node `index` at `level` (1 = finest): every level
// is in tree b, whichever way graphs/min_max_levels.ron built it.
fn tree_node(level: u32, index: i32, slice: u32) -> vec2<f32> {
    let offset = i32(level_offset(epipolar.tree.x, level));
    return unpack2x16float(textureLoad(min_max_tree_b, vec2(offset + index, i32(slice)), 0).x);
}

fn slice_span(seg: LightSegment, slice: u32) -> SliceSpan {
    return span_along(textureLoad(slice_uv, vec2(slice, 0u), 0), seg.uv_a, seg.uv_b);
}

// Light depth at slice sample k (linear in k along the segment).
fn span_depth(seg: LightSegment, span: SliceSpan, k: f32) -> f32 {
    return mix(seg.depth.x, seg.depth.y, (k - span.k_a) / (span.k_b - span.k_a));
}

// Integral to infinity at the end of the section of samples [k, k + count): sample k stands
// for [k - 1/2, k + 1/2] (the midpoint rule), the last section ends at the segment's end.
fn span_to_infinity(ray: ViewRay, seg: LightSegment, span: SliceSpan, k: i32, count: i32) -> vec3<f32> {
    let end = min(f32(k + count) - 0.5, span.k_b);
    return to_infinity(ray, distance_at(seg, (end - span.k_a) / (span.k_b - span.k_a)));
}

// PCF visibility (times the shaft colour) of slice sample k.
fn span_visibility(seg: LightSegment, span: SliceSpan, k: i32) -> vec3<f32> {
    let uv = span.origin + span.dir * f32(k);
    return pcf(uv, span_depth(seg, span, f32(k))) * shaft_color(uv);
}

// Every shadow-map sample of the slice the segment covers, one PCF sample each: what the
// tree walk computes without skipping (epipolar without trees).
fn march_slice_texels(ray: ViewRay, seg: LightSegment, slice: u32) -> vec3<f32> {
    let span = slice_span(seg, slice);
    if !span.valid {
        return march_plain(ray, seg, 2u * u32(light.radiance.w));
    }
    let last = i32(floor(span.k_b + 0.5));
    var prev = to_infinity(ray, seg.s.x);
    var sum = vec3(0.0);
    for (var k = i32(floor(span.k_a + 0.5)); k <= last; k++) {
        iterations++;
        let cur = span_to_infinity(ray, seg, span, k, 1);
        sum += (prev - cur) * span_visibility(seg, span, k);
        prev = cur;
    }
    return sum;
}

// Walks the slice's samples the segment covers: takes the coarsest aligned node, skips nodes
// the segment's end clearances are wholly above (lit) or below (shadowed), descends
// otherwise, and takes one PCF sample at the finest.
fn march_trees(ray: ViewRay, seg: LightSegment, slice: u32) -> vec3<f32> {
    let span = slice_span(seg, slice);
    if !span.valid {
        return march_plain(ray, seg, 2u * u32(light.radiance.w));
    }
    let r = i32(epipolar.tree.x);
    let levels = firstTrailingBit(max(epipolar.tree.y, 2u));
    let last = i32(floor(span.k_b + 0.5));
    var k = i32(floor(span.k_a + 0.5));
    var level = walk_level(k, last, r, levels);
    var prev = to_infinity(ray, seg.s.x);
    var sum = vec3(0.0);
    // Every iteration advances by one section.
    for (var guard = 0u; k <= last && guard < 2u * u32(r) + 64u; guard++) {
        // Descends until a node decides, or to the finest level: node loads alone, so that
        // the PCF and the table lookup below run once per section.
        var v = vec3(-1.0);
        for (; level > 0u; level--) {
            iterations++;
            let node = tree_node(level, k >> level, slice);
            // Clearances 1 - depth (what the tree bounds); strict, as equal clearances may
            // come from unequal depths.
            let c0 = 1.0 - span_depth(seg, span, f32(k));
            let c1 = 1.0 - span_depth(seg, span, f32(k + (1i << level) - 1));
            if SKIP_LIT && min(c0, c1) > node.y {
                v = vec3(1.0);
                break;
            }
            if max(c0, c1) < node.x {
                v = vec3(0.0);
                break;
            }
            descents++;
        }
        if level == 0u {
            iterations++;
            pcf_samples++;
            v = span_visibility(seg, span, k);
        }
        let count = 1i << level;
        let cur = span_to_infinity(ray, seg, span, k, count);
        sum += (prev - cur) * v;
        prev = cur;
        k += count;
        level = walk_level(k, last, r, levels);
    }
    return sum;
}

// A listed epipolar sample: its texel, slice, view ray and light segment.
struct EpipolarSample {
    texel: vec2<u32>,
    ray: ViewRay,
    seg: LightSegment,
}

fn epipolar_sample(index: u32) -> EpipolarSample {
    let n = epipolar.counts.y;
    let texel = vec2(index % n, index / n);
    let ndc = textureLoad(coordinates, texel, 0).xy;
    let ray = view_ray(ndc, textureLoad(epipolar_z, texel, 0).x);
    return EpipolarSample(texel, ray, light_segment(ray));
}

fn store_sample(e: EpipolarSample, sum: vec3<f32>) {
    if COUNT_ITERATIONS {
        textureStore(initial_inscatter, e.texel, vec4(f32(iterations), f32(pcf_samples), f32(descents), 1.0));
        return;
    }
    textureStore(initial_inscatter, e.texel, vec4(light_factor(e.ray) * sum, 1.0));
}

// Plain and tree marches are separate functions so that each entry point binds only what
// its variant reads.
fn ray_march_plain(id: u32) {
    if id >= march_count {
        return;
    }
    let e = epipolar_sample(march_list[id]);
    var sum = outside_part(e.ray, e.seg);
    if e.seg.valid {
        sum += march_slice_texels(e.ray, e.seg, e.texel.y);
    }
    store_sample(e, sum);
}

fn ray_march_trees(id: u32) {
    if id >= march_count {
        return;
    }
    march_trees_sample(march_list[id]);
}

fn march_trees_sample(index: u32) {
    let e = epipolar_sample(index);
    var sum = outside_part(e.ray, e.seg);
    if e.seg.valid {
        sum += march_trees(e.ray, e.seg, e.texel.y);
    }
    store_sample(e, sum);
}

// The masked alternative to the work list: a thread per sample, and the samples refinement
// did not make their own source leave at once (what a stencil test does for a fragment pass).
fn ray_march_trees_masked(id: vec2<u32>) {
    if id.x >= epipolar.counts.y || id.y >= epipolar.counts.x {
        return;
    }
    let source = textureLoad(interpolation_source, id, 0).x;
    if !sample_valid(textureLoad(epipolar_z, id, 0).x) || (source & 0xFFFFu) != (source >> 16u) {
        return;
    }
    march_trees_sample(id.y * epipolar.counts.y + id.x);
}

// Fix-up of one listed pixel: direct march, fewer steps, no trees, composited.
fn fixup(id: u32) {
    if id >= fixup_count {
        return;
    }
    use_own_ray();
    let width = u32(camera.screen.x);
    let pixel = vec2(fixup_list[id] % width, fixup_list[id] / width);
    let ndc = (vec2<f32>(pixel) + vec2(0.5)) * camera.screen.zw * vec2(2.0, -2.0) + vec2(-1.0, 1.0);
    let ray = view_ray(ndc, textureLoad(camera_z, pixel, 0).x);
    let seg = light_segment(ray);
    var sum = outside_part(ray, seg);
    if seg.valid {
        sum += march_plain(ray, seg, epipolar.tree.z);
    }
    let background = textureLoad(scene_radiance, pixel, 0);
    let attenuation = transmittance(medium, ray.length);
    let radiance = background.xyz * attenuation + light_factor(ray) * sum;
    textureStore(scattered, pixel, vec4(radiance, background.w));
}
