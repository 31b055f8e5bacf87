// Refine sample locations: one thread per segment between two initial samples of a slice (64
// segments to a workgroup, workgroup y = slice). Ray-marching samples (initial ones and both
// sides of every depth break) are set as 1-bit flags in the thread's own words, with no
// workgroup memory, atomics or barriers (which lavapipe runs lane by lane); each sample's
// interpolation source is the nearest set bit at or below it (firstLeadingBit) and the
// nearest at or above it (the last one met walking down the segment), packed
// left | right << 16. Initial samples are denser in segments near the epipole. Neighbours
// break where their camera z differs by more than the threshold times the nearer one (a
// relative depth, so the same for a scene at any scale) or, with the pass's define
// INSCATTER_CRITERION, where their coarse unshadowed inscattering differs by more than the
// threshold times the larger (POINT_LIGHT picks the table or the sun's closed form); an
// invalid neighbour always breaks. With the define OUTDOOR (epipolar_outdoor.ron) they break
// on either: the camera z as above, or the share of light the air along the ray takes,
// 1 - T_view from the transmittance table (what the unshadowed inscattering grows with
// where the sunlight is alike, and cheap), by more than the inscattering threshold times
// the larger: near the horizon the sky's path through the air changes fast while its depth
// does not. Rule: refine.rs.
#include "epipolar/common.wgsl"
#if INSCATTER_CRITERION
#include "epipolar/unshadowed.wgsl"
#endif
#if OUTDOOR
#include "epipolar/outdoor_ray.wgsl"
#endif

@group(0) @binding(3) var epipolar_z: texture_2d<f32>;
@group(0) @binding(4) var interpolation_source: texture_storage_2d<r32uint, write>;
@group(0) @binding(5) var coordinates: texture_2d<f32>;
#if INSCATTER_CRITERION
@group(0) @binding(6) var<uniform> medium: Medium;
@group(0) @binding(7) var point_light_table: texture_2d<f32>;
@group(0) @binding(8) var linear_clamp: sampler;
#endif
#if OUTDOOR
@group(0) @binding(9) var<uniform> atmosphere: Atmosphere;
@group(0) @binding(10) var<uniform> sun: Sun;
@group(0) @binding(11) var transmittance_table: texture_2d<f32>;
@group(0) @binding(13) var linear_clamp: sampler;

// The share of light the air along the sample's ray scatters or absorbs, 1 - T_view (rgb):
// where it changes, the ray's unshadowed inscattering does.
fn outdoor_coarse(texel: vec2<u32>, z: f32) -> vec3<f32> {
    let ray = outdoor_ray(textureLoad(coordinates, texel, 0).xy, z);
    return vec3(1.0) - transmittance_along(ray.eye.h, ray.eye.r, ray.b, ray.end);
}
#endif

const REFINE_THREADS: u32 = 64u;
// Segments hold up to 256 intervals, so 257 flags.
const MAX_STEP: u32 = 256u;
const FLAG_WORDS: u32 = 9u;

#if INSCATTER_CRITERION
// The unshadowed inscattering along sample `texel`'s view ray.
fn coarse_inscatter(texel: vec2<u32>, z: f32) -> vec3<f32> {
    let ray = view_ray(textureLoad(coordinates, texel, 0).xy, z);
#if POINT_LIGHT
    return unshadowed_positional(ray);
#else
    return unshadowed_directional(ray);
#endif
}
#endif

fn breaks(texel: vec2<u32>) -> bool {
    let next = texel + vec2(1u, 0u);
    let z0 = textureLoad(epipolar_z, texel, 0).x;
    let z1 = textureLoad(epipolar_z, next, 0).x;
    if !sample_valid(z0) || !sample_valid(z1) {
        return true;
    }
#if OUTDOOR
    if abs(z0 - z1) > epipolar.thresholds.x * min(z0, z1) {
        return true;
    }
    let a = outdoor_coarse(texel, z0);
    let b = outdoor_coarse(next, z1);
    return any(abs(a - b) > epipolar.thresholds.w * max(a, b));
#endif
#if INSCATTER_CRITERION
    let l0 = coarse_inscatter(texel, z0);
    let l1 = coarse_inscatter(next, z1);
    let apart = abs(l0 - l1) > epipolar.thresholds.w * max(l0, l1);
    return any(apart);
#else
    return abs(z0 - z1) > epipolar.thresholds.x * min(z0, z1);
#endif
}

// Nearest flag at or below k (flag 0 is always set).
fn flag_at_or_below(flags: ptr<function, array<u32, FLAG_WORDS>>, k: u32) -> u32 {
    var word = k / 32u;
    var bits = (*flags)[word] & (0xFFFFFFFFu >> (31u - k % 32u));
    while bits == 0u && word > 0u {
        word -= 1u;
        bits = (*flags)[word];
    }
    return word * 32u + firstLeadingBit(bits);
}

fn is_set(flags: ptr<function, array<u32, FLAG_WORDS>>, k: u32) -> bool {
    return ((*flags)[k / 32u] & (1u << (k % 32u))) != 0u;
}

fn set_flag(flags: ptr<function, array<u32, FLAG_WORDS>>, k: u32) {
    (*flags)[k / 32u] |= 1u << (k % 32u);
}

@compute @workgroup_size(REFINE_THREADS)
fn refine_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let samples = epipolar.counts.y;
    let step = clamp(epipolar.counts.z, 1u, MAX_STEP);
    let density = max(epipolar.counts.w, 1u);
    let segment = id.x;
    let slice = id.y;
    let first = segment * step;
    if first >= samples - 1u || slice >= epipolar.counts.x {
        return;
    }
    let last = min(first + step, samples - 1u);
    let len = last - first;

    var local_step = step;
    let epipole = light_screen_position(light_clip());
    let on_screen = light_on_screen(epipole, screen_border());
    // Near the epipole, on screen or just off it, the inscattering climbs steeply.
    let p = textureLoad(coordinates, vec2(first, slice), 0).xy;
    let near = p.x > -2.0 && length((p - epipole) * pixels_per_ndc()) < f32(density * step);
    if (on_screen && segment < density) || near {
        local_step = max(step / density, 1u);
    }
    var flags: array<u32, FLAG_WORDS>;
    for (var k = 0u; k <= len; k++) {
        if k % local_step == 0u || k == len {
            set_flag(&flags, k);
        }
        if k < len && breaks(vec2(first + k, slice)) {
            set_flag(&flags, k);
            set_flag(&flags, k + 1u);
        }
    }

    // Each segment writes its samples [first, last); the final segment also writes the last.
    var right = len;
    for (var j = 0u; j <= len; j++) {
        let k = len - j;
        if is_set(&flags, k) {
            right = k;
        }
        if k < len || last == samples - 1u {
            let left = first + flag_at_or_below(&flags, k);
            textureStore(interpolation_source, vec2(first + k, slice), vec4(left | ((first + right) << 16u)));
        }
    }
}
