// Brute-force reference (docs/technique.md section 2): per pixel, the view ray is clipped to the
// light's frustum (and a spot light's cone) and marched one shadow-map texel at a time in light
// projection space, perspective-correct; each step adds the difference of the "to infinity"
// integral at its ends times the 2x2 PCF visibility at its middle. Outside the frustum a
// point light or the sun lights the medium, a spot light does not. The result is the scene
// radiance attenuated over the ray plus the inscattering.
//
// The variants in brute_force/ include this file and define only what they read:
//   fn to_infinity(g: Geometry, s: f32) -> vec3<f32>   integral from s to infinity (unscaled)
//   fn light_factor(ray: ViewRay) -> vec3<f32>         factor applied once per pixel
//   fn shaft_color(uv: vec2<f32>) -> vec3<f32>         stained-glass colour (1 without)
#include "common/medium.wgsl"

@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> light: Light;
@group(0) @binding(2) var<uniform> medium: Medium;
@group(0) @binding(3) var camera_depth: texture_depth_2d;
@group(0) @binding(4) var shadow_map: texture_depth_2d;
@group(0) @binding(5) var shadow_compare: sampler_comparison;
@group(0) @binding(6) var point_light_table: texture_2d<f32>;
@group(0) @binding(7) var light_color: texture_2d<f32>;
@group(0) @binding(8) var linear_clamp: sampler;
@group(0) @binding(9) var scene_radiance: texture_2d<f32>;
@group(0) @binding(10) var scattered: texture_storage_2d<rgba32float, write>;

// Longest march in steps (a ray crossing the whole map diagonally takes about 1.5 x size steps
// per substep).
const MAX_STEPS: u32 = 16384u;

// Steps per shadow-map texel crossed: more than one samples the PCF's slope within a texel.
override SUBSTEPS: f32 = 1.0;

struct ViewRay {
    origin: vec3<f32>,
    dir: vec3<f32>,
    // traced length: to the surface, at most the far-plane distance
    length: f32,
    // surface radiance (0 for the sky)
    radiance: vec3<f32>,
}

fn view_ray(pixel: vec2<u32>) -> ViewRay {
    let size = vec2<f32>(textureDimensions(camera_depth));
    let uv = (vec2<f32>(pixel) + 0.5) / size;
    let ndc = vec2(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0);
    let depth = textureLoad(camera_depth, pixel, 0);
    let far = camera.inv_view_proj * vec4(ndc, 1.0, 1.0);
    var ray: ViewRay;
    ray.origin = camera.position.xyz;
    ray.dir = normalize(far.xyz / far.w - ray.origin);
    ray.length = camera.clip.y;
    ray.radiance = vec3(0.0);
    if depth < 1.0 {
        let hit = camera.inv_view_proj * vec4(ndc, depth, 1.0);
        ray.length = min(length(hit.xyz / hit.w - ray.origin), camera.clip.y);
        ray.radiance = textureLoad(scene_radiance, pixel, 0).xyz;
    }
    return ray;
}

// Part [lo, hi] of the ray (in distances) inside the light's clip volume
// -w <= x, y <= w, 0 <= z <= w, by clipping the homogeneous segment (Liang-Barsky).
fn clip_to_frustum(ray: ViewRay) -> vec2<f32> {
    let c0 = light.view_proj * vec4(ray.origin, 1.0);
    let c1 = light.view_proj * vec4(ray.origin + ray.dir * ray.length, 1.0);
    let d = c1 - c0;
    var lo = 0.0;
    var hi = 1.0;
    // Each plane as (value at start, change along the segment) of a quantity that must be >= 0.
    let planes = array(
        vec2(c0.w + c0.x, d.w + d.x),
        vec2(c0.w - c0.x, d.w - d.x),
        vec2(c0.w + c0.y, d.w + d.y),
        vec2(c0.w - c0.y, d.w - d.y),
        vec2(c0.z, d.z),
        vec2(c0.w - c0.z, d.w - d.z),
    );
    for (var i = 0u; i < 6u; i++) {
        let p = planes[i];
        if abs(p.y) < 1e-12 {
            if p.x < 0.0 {
                return vec2(1.0, 0.0);
            }
            continue;
        }
        let t = -p.x / p.y;
        if p.y > 0.0 {
            lo = max(lo, t);
        } else {
            hi = min(hi, t);
        }
    }
    return vec2(lo, hi) * ray.length;
}

// Part of the ray inside a spot light's cone (one nappe is convex: one interval at most).
// Solved in s' = s - t_c from the ray's point nearest the light: near the apex the two roots
// are close, and coefficients of the camera's size would round them by far more than h.
fn clip_to_cone(ray: ViewRay, range_camera: vec2<f32>) -> vec2<f32> {
    let axis = light.direction.xyz;
    let cos2 = light.direction.w * light.direction.w;
    let v = ray.dir;
    let t_c = dot(light.position.xyz - ray.origin, v);
    let o = ray.origin + v * t_c - light.position.xyz;
    let range = range_camera - t_c;
    let a = dot(v, axis) * dot(v, axis) - cos2;
    let b = 2.0 * (dot(o, axis) * dot(v, axis) - cos2 * dot(o, v));
    let c = dot(o, axis) * dot(o, axis) - cos2 * dot(o, o);
    // Candidate boundaries: the roots, and the range ends; keep the stretch whose middle is inside.
    var t = array(range.x, range.y, range.x, range.y);
    let disc = b * b - 4.0 * a * c;
    if disc >= 0.0 && abs(a) > 1e-12 {
        let r = sqrt(disc);
        let q = -0.5 * (b + sign(b) * r);
        var t0 = q / a;
        var t1 = c / q;
        if abs(q) < 1e-30 {
            t1 = t0;
        }
        t[2] = clamp(min(t0, t1), range.x, range.y);
        t[3] = clamp(max(t0, t1), range.x, range.y);
    }
    // Sorted stretch ends: range.x <= t[2] <= t[3] <= range.y.
    let ends = array(range.x, t[2], t[3], range.y);
    var lo = 3.0e38;
    var hi = -3.0e38;
    for (var i = 0u; i < 3u; i++) {
        let m = 0.5 * (ends[i] + ends[i + 1u]);
        let p = o + v * m;
        let inside = dot(p, axis) > 0.0 && dot(p, axis) * dot(p, axis) >= cos2 * dot(p, p);
        if inside && ends[i + 1u] > ends[i] {
            lo = min(lo, ends[i]);
            hi = max(hi, ends[i + 1u]);
        }
    }
    if hi <= lo {
        return vec2(1.0, 0.0);
    }
    return vec2(lo, hi) + t_c;
}

// Integral from s to infinity, up to the per-ray factor: exp(-beta s) (sun) or
// exp(-beta s) G(h, s_c + s) (point, spot).
struct Geometry {
    h: f32,
    s_c: f32,
}

fn geometry(ray: ViewRay) -> Geometry {
    let t0 = dot(light.position.xyz - ray.origin, ray.dir);
    let h = length(light.position.xyz - (ray.origin + ray.dir * t0));
    return Geometry(h, -t0);
}

// Shadow-map UV and depth of the point at distance s, and its clip w.
fn shadow_at(ray: ViewRay, s: f32) -> vec4<f32> {
    let c = light.view_proj * vec4(ray.origin + ray.dir * s, 1.0);
    let ndc = c.xyz / c.w;
    return vec4(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5, ndc.z, c.w);
}

fn pcf(s: vec4<f32>) -> f32 {
    return textureSampleCompareLevel(shadow_map, shadow_compare, s.xy, s.z);
}

// Step count of the march over [lo, hi]: SUBSTEPS per shadow-map texel crossed.
fn step_count(ray: ViewRay, lo: f32, hi: f32) -> u32 {
    let a = shadow_at(ray, lo);
    let b = shadow_at(ray, hi);
    let texels = length((b.xy - a.xy) * light.radiance.w);
    return clamp(u32(ceil(texels * SUBSTEPS)), 1u, MAX_STEPS);
}

// Distance at fraction t of the shadow-map segment from lo to hi: s / w and 1 / w are linear
// in light projection space, s is their ratio.
fn distance_at(w_lo: f32, w_hi: f32, lo: f32, hi: f32, t: f32) -> f32 {
    let inv_w = mix(1.0 / w_lo, 1.0 / w_hi, t);
    let s_over_w = mix(lo / w_lo, hi / w_hi, t);
    return s_over_w / inv_w;
}

// Marches [lo, hi] texel by texel (SUBSTEPS steps a texel).
fn march(ray: ViewRay, g: Geometry, lo: f32, hi: f32) -> vec3<f32> {
    let n = step_count(ray, lo, hi);
    let w_lo = shadow_at(ray, lo).w;
    let w_hi = shadow_at(ray, hi).w;
    var sum = vec3(0.0);
    var prev = to_infinity(g, lo);
    for (var i = 0u; i < n; i++) {
        let s1 = distance_at(w_lo, w_hi, lo, hi, f32(i + 1u) / f32(n));
        let mid = distance_at(w_lo, w_hi, lo, hi, (f32(i) + 0.5) / f32(n));
        let next = to_infinity(g, s1);
        let at = shadow_at(ray, mid);
        sum += (prev - next) * (pcf(at) * shaft_color(at.xy));
        prev = next;
    }
    return sum;
}

// Inscattering of the whole ray, before the per-ray light factor.
fn inscatter(ray: ViewRay, g: Geometry) -> vec3<f32> {
    var range = clip_to_frustum(ray);
    let spot = light.kind.x == LIGHT_SPOT;
    if spot && range.y > range.x {
        range = clip_to_cone(ray, range);
    }
    var sum = vec3(0.0);
    if range.y > range.x {
        sum = march(ray, g, range.x, range.y);
    }
    if !spot {
        // Outside the frustum the medium is lit.
        let lo = clamp(range.x, 0.0, ray.length);
        let hi = clamp(max(range.y, range.x), 0.0, ray.length);
        if range.y <= range.x {
            sum += to_infinity(g, 0.0) - to_infinity(g, ray.length);
        } else {
            sum += to_infinity(g, 0.0) - to_infinity(g, lo);
            sum += to_infinity(g, hi) - to_infinity(g, ray.length);
        }
    }
    return sum;
}

fn in_screen(pixel: vec2<u32>) -> bool {
    return all(pixel < textureDimensions(scattered));
}

// One pixel: attenuated surface radiance plus inscattering.
fn run(pixel: vec2<u32>) {
    if !in_screen(pixel) {
        return;
    }
    let ray = view_ray(pixel);
    let inscattered = light_factor(ray) * inscatter(ray, geometry(ray));
    let color = ray.radiance * transmittance(medium, ray.length) + inscattered;
    textureStore(scattered, pixel, vec4(color, 1.0));
}
