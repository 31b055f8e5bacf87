// Refine sample locations: one workgroup per segment between two initial samples of a slice
// (workgroup x = segment, y = slice). Ray-marching samples (initial ones and both sides of
// every depth break) are set as 1-bit flags in workgroup memory; each sample's interpolation
// source is the nearest set bit at or below it (firstLeadingBit) and at or above it
// (firstTrailingBit), packed left | right << 16. Initial samples are denser in segments near
// the epipole. Rule: refine.rs.
#include "epipolar/common.wgsl"

@group(0) @binding(3) var epipolar_z: texture_2d<f32>;
@group(0) @binding(4) var interpolation_source: texture_storage_2d<r32uint, write>;
@group(0) @binding(5) var coordinates: texture_2d<f32>;

const REFINE_THREADS: u32 = 64u;
// Segments hold up to 256 intervals, so 257 flags.
const MAX_STEP: u32 = 256u;
const FLAG_WORDS: u32 = 9u;

var<workgroup> marched: array<atomic<u32>, FLAG_WORDS>;

fn breaks(z0: f32, z1: f32) -> bool {
    return !sample_valid(z0) || !sample_valid(z1) || abs(z0 - z1) > epipolar.thresholds.x;
}

fn set_flag(k: u32) {
    atomicOr(&marched[k / 32u], 1u << (k % 32u));
}

// Nearest flag at or below k (flag 0 is always set).
fn flag_at_or_below(k: u32) -> u32 {
    var word = k / 32u;
    var bits = atomicLoad(&marched[word]) & (0xFFFFFFFFu >> (31u - k % 32u));
    while bits == 0u && word > 0u {
        word -= 1u;
        bits = atomicLoad(&marched[word]);
    }
    return word * 32u + firstLeadingBit(bits);
}

// Nearest flag at or above k (the segment's last flag is always set).
fn flag_at_or_above(k: u32) -> u32 {
    var word = k / 32u;
    var bits = atomicLoad(&marched[word]) & (0xFFFFFFFFu << (k % 32u));
    while bits == 0u && word + 1u < FLAG_WORDS {
        word += 1u;
        bits = atomicLoad(&marched[word]);
    }
    return word * 32u + firstTrailingBit(bits);
}

@compute @workgroup_size(REFINE_THREADS)
fn refine_main(
    @builtin(workgroup_id) group: vec3<u32>,
    @builtin(local_invocation_index) thread: u32,
) {
    let samples = epipolar.counts.y;
    let step = clamp(epipolar.counts.z, 1u, MAX_STEP);
    let density = max(epipolar.counts.w, 1u);
    let slice = group.y;
    let first = group.x * step;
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
    if (on_screen && group.x < density) || near {
        local_step = max(step / density, 1u);
    }

    for (var w = thread; w < FLAG_WORDS; w += REFINE_THREADS) {
        atomicStore(&marched[w], 0u);
    }
    workgroupBarrier();

    for (var k = thread; k <= len; k += REFINE_THREADS) {
        if k % local_step == 0u || k == len {
            set_flag(k);
        }
        if k < len {
            let z0 = textureLoad(epipolar_z, vec2(first + k, slice), 0).x;
            let z1 = textureLoad(epipolar_z, vec2(first + k + 1u, slice), 0).x;
            if breaks(z0, z1) {
                set_flag(k);
                set_flag(k + 1u);
            }
        }
    }
    workgroupBarrier();

    // Each segment writes its samples [first, last); the final segment also writes the last.
    for (var k = thread; k <= len; k += REFINE_THREADS) {
        if k < len || last == samples - 1u {
            let left = first + flag_at_or_below(k);
            let right = first + flag_at_or_above(k);
            textureStore(interpolation_source, vec2(first + k, slice), vec4(left | (right << 16u)));
        }
    }
}
