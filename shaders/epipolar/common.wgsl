// Shared by every epipolar kernel: the sampling parameters, the scene's camera and light,
// the sentinels of invalid slices and samples, and screen-space helpers. Mirrors
// crates/passes-scatter/src/epipolar (uniforms.rs, mod.rs, end_points.rs).
#include "common/scene_types.wgsl"

struct EpipolarParams {
    // slices S, samples per slice N, initial step, epipole density factor
    counts: vec4<u32>,
    // min/max resolution R, maximum step (a power of two), fix-up steps, 0
    tree: vec4<u32>,
    // refine threshold, bilateral depth threshold T, fix-up minimum weight, 0
    thresholds: vec4<f32>,
    // maximum tracing distance, 0, 0, 0
    ranges: vec4<f32>,
}

@group(0) @binding(0) var<uniform> epipolar: EpipolarParams;
@group(0) @binding(1) var<uniform> camera: Camera;
@group(0) @binding(2) var<uniform> light: Light;

// Indirect dispatch arguments of a compacted list: groups counted as the list grows.
struct IndirectArgs {
    groups: atomic<u32>,
    groups_y: u32,
    groups_z: u32,
    unused: u32,
}

const INVALID_NDC: f32 = -1.0e4;
const INVALID_Z: f32 = -1.0e30;
const MAX_LIGHT_NDC: f32 = 100.0;
const MIN_SLICE_PIXELS: f32 = 1.0e-3;

// Half extent of the rectangle of outermost pixel centres.
fn screen_border() -> vec2<f32> {
    return vec2(1.0) - camera.screen.zw;
}

fn pixels_per_ndc() -> vec2<f32> {
    return camera.screen.xy * 0.5;
}

// The light in camera clip space: its position, or for a directional light the direction
// towards it (w = 0).
fn light_clip() -> vec4<f32> {
    if light.position.w == 0.0 {
        return camera.view_proj * vec4(-light.direction.xyz, 0.0);
    }
    return camera.view_proj * vec4(light.position.xyz, 1.0);
}

// The epipole; behind the camera the convergence point, near w = 0 clamped along its direction.
fn light_screen_position(clip: vec4<f32>) -> vec2<f32> {
    let xy = clip.xy;
    let w = clip.w;
    var towards = xy;
    if w < 0.0 {
        towards = -xy;
    }
    if abs(w) * MAX_LIGHT_NDC < length(xy) {
        return normalize(towards) * MAX_LIGHT_NDC;
    }
    if w == 0.0 {
        return vec2(0.0);
    }
    return xy / w;
}

fn light_on_screen(p: vec2<f32>, border: vec2<f32>) -> bool {
    return abs(p.x) <= border.x && abs(p.y) <= border.y;
}

// Entries of valid slices lie on or inside the border; invalid ones hold INVALID_NDC.
fn slice_valid(ends: vec4<f32>) -> bool {
    return ends.x > -2.0;
}

fn sample_valid(z: f32) -> bool {
    return z != INVALID_Z;
}

struct ViewRay {
    origin: vec3<f32>,
    dir: vec3<f32>,
    length: f32,
}

// Camera ray through an NDC position, as long as the surface (camera z along the view axis).
fn view_ray(ndc: vec2<f32>, z: f32) -> ViewRay {
    let p = camera.inv_view_proj * vec4(ndc, 0.5, 1.0);
    let origin = camera.position.xyz;
    let dir = normalize(p.xyz / p.w - origin);
    let along = max(dot(dir, camera.forward.xyz), 1.0e-6);
    return ViewRay(origin, dir, min(z / along, epipolar.ranges.x));
}
