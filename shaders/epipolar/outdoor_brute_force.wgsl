// The outdoor reference (epipolar_outdoor.ron, brute_force 1): every pixel marches its own
// ray through every cascade from the first (which holds the camera), one step per texel of
// the cascade's map along the ray's UV line, each step's single scattering integrated in
// closed form (atmosphere/common.wgsl's march_step_at: the air's exponential within the
// step, the sunlight from the transmittance table at its weighted centre) and gated by the
// PCF visibility at the step's middle, against the running transmittance to the camera,
// plus the multiple-scattering table's orders past the first, which no shadow gates.
// Past the last cascade (and in any gap a light box leaves between two) the ray goes on
// unshadowed with atmosphere.counts.w steps of the march plan (crowded where the air is
// densest). No epipolar sampling, no trees and no cumulative knots: what the epipolar
// passes approximate, it steps.
#include "epipolar/common.wgsl"
#include "epipolar/outdoor_ray.wgsl"
#include "atmosphere/multiple_scattering_lookup.wgsl"
#include "epipolar/outdoor_cascades.wgsl"
#include "epipolar/outdoor_composite.wgsl"

@group(0) @binding(3) var<uniform> atmosphere: Atmosphere;
@group(0) @binding(4) var<uniform> sun: Sun;
@group(0) @binding(5) var transmittance_table: texture_2d<f32>;
@group(0) @binding(6) var linear_clamp: sampler;
@group(0) @binding(7) var<uniform> cascades: Cascades;
@group(0) @binding(8) var cascade_shadow: texture_depth_2d_array;
@group(0) @binding(9) var shadow_compare: sampler_comparison;
@group(0) @binding(10) var camera_depth: texture_depth_2d;
@group(0) @binding(11) var scene_radiance: texture_2d<f32>;
@group(0) @binding(12) var outdoor_brute: texture_storage_2d<rgba32float, write>;
@group(0) @binding(13) var multiple_scattering_table: texture_2d<f32>;

struct BruteMarch {
    radiance: vec3<f32>,
    transmittance: vec3<f32>,
}

// One step [ta, tb] of the ray, its scattering gated by visibility v.
fn brute_step(acc: BruteMarch, ray: OutdoorRay, ta: f32, tb: f32, v: f32) -> BruteMarch {
    var out = acc;
    if tb <= ta {
        return out;
    }
    let s = march_step_at(ray.eye.h, ray.eye.r, ray.b, ray.eye.r * ray.eye.mu_s, ray.nu, ta, tb);
    let source = (s.rayleigh * rayleigh_phase(ray.nu) + s.mie * mie_phase(ray.nu))
        * transmittance_to_sun(s.h, s.r, s.mu_s);
    // The orders past the first light shadowed air too.
    let multiple = (s.rayleigh + s.mie) * multiple_scattering(s.h, s.mu_s);
    out.radiance += acc.transmittance * (source * v + multiple);
    out.transmittance *= s.transmittance;
    return out;
}

// Unshadowed steps of the march plan over [t0, t1].
fn brute_unshadowed(acc_in: BruteMarch, ray: OutdoorRay, t0: f32, t1: f32) -> BruteMarch {
    var acc = acc_in;
    if t1 <= t0 {
        return acc;
    }
    let plan = march_plan(atmosphere.counts.w, t0, t1, clamp(-ray.b, t0, t1), ray.eye.h,
                          ray.eye.r, ray.b);
    for (var i = 0u; i < plan.n; i++) {
        let seg = plan_segment(plan, i);
        acc = brute_step(acc, ray, seg.x, seg.y, 1.0);
    }
    return acc;
}

// One step per texel of cascade c along the piece's UV line.
fn brute_piece(acc_in: BruteMarch, ray: OutdoorRay, c: u32, piece: CascadePiece) -> BruteMarch {
    var acc = acc_in;
    let size = f32(cascades.counts.z);
    let texels = max(abs(piece.uv_b.x - piece.uv_a.x), abs(piece.uv_b.y - piece.uv_a.y)) * size;
    let n = max(u32(ceil(texels)), 1u);
    for (var j = 0u; j < n; j++) {
        let tau = (f32(j) + 0.5) / f32(n);
        let v = cascade_pcf(c, mix(piece.uv_a, piece.uv_b, tau),
                            mix(piece.depth.x, piece.depth.y, tau));
        let ta = mix(piece.t.x, piece.t.y, f32(j) / f32(n));
        let tb = mix(piece.t.x, piece.t.y, f32(j + 1u) / f32(n));
        acc = brute_step(acc, ray, ta, tb, v);
    }
    return acc;
}

@compute @workgroup_size(8, 8)
fn outdoor_brute_force_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = vec2<u32>(camera.screen.xy);
    if id.x >= size.x || id.y >= size.y {
        return;
    }
    let d = textureLoad(camera_depth, id.xy, 0);
    let z = camera.clip.x * camera.clip.y / (camera.clip.y - d * (camera.clip.y - camera.clip.x));
    let ndc = (vec2<f32>(id.xy) + vec2(0.5)) * camera.screen.zw * vec2(2.0, -2.0) + vec2(-1.0, 1.0);
    let ray = outdoor_ray(ndc, z);
    var acc = BruteMarch(vec3(0.0), vec3(1.0));
    var covered = 0.0;
    for (var c = 0u; c < cascades.counts.x; c++) {
        let piece = cascade_piece(ray, c, c == 0u, ray.end);
        if !piece.valid {
            continue;
        }
        acc = brute_unshadowed(acc, ray, covered, piece.t.x);
        acc = brute_piece(acc, ray, c, piece);
        covered = max(covered, piece.t.y);
    }
    acc = brute_unshadowed(acc, ray, covered, ray.end);
    let surface = textureLoad(scene_radiance, id.xy, 0);
    let radiance = composite_outdoor(ray, surface.rgb, acc.radiance * sun.irradiance.rgb,
                                     acc.transmittance);
    textureStore(outdoor_brute, id.xy, vec4(radiance, surface.w));
}
