// The sky without tables, the reference the tables are measured against: SINGLE
// scattering only (no multiple-scattering term, whatever atmosphere.counts.x says). Each
// pixel marches the parts of its view ray outside the planet's shadow (the cylinder behind
// it, atmosphere/common.wgsl's shadow_interval) with atmosphere.counts.w steps of
// common.wgsl's march plan (crowded where the air is densest), each step's sunlight dimmed
// by a nested Gauss-Legendre quadrature of the optical depth to the top towards the sun
// (max(2, counts.w / 32) segments of 4 points a leg, 8 at the default 256 steps) at the
// step's weighted centre and integrated in closed form over the step against the view ray's
// own transmittance (common.wgsl's march_step_at); the shadowed part adds only its
// transmittance, by the same nested quadrature.
// sky_brute_force_main: a surface pixel (camera_depth < 1) gives scene_radiance *
// T_sun(surface) * T_view + inscatter over the whole distance to the surface (no volume
// depth here); a sky pixel the inscatter to the top or the ground plus the sun's disc
// (irradiance / (pi alpha^2) times the ray's transmittance, where the ray is within the
// sun's angular radius and does not meet the ground). sky_dome_brute_force_main: the dome
// of atmosphere/sky_dome.wgsl (same directions, no sun disc; a = the mean over rgb of the
// view ray's transmittance, 0 where it meets the ground).
@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> atmosphere: Atmosphere;
@group(0) @binding(15) var<uniform> sun: Sun;
@group(0) @binding(2) var camera_depth: texture_depth_2d;
@group(0) @binding(3) var scene_radiance: texture_2d<f32>;

#include "common/scene_types.wgsl"
#include "common/pixel_ray.wgsl"
#include "atmosphere/view.wgsl"

struct FullscreenIn {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

// Segments a leg of the nested quadrature: 8 at the default 256 steps (1e-5 relative).
fn nested_segments() -> u32 {
    return max(2u, atmosphere.counts.w / 32u);
}

fn sun_transmittance_nested(h: f32, r: f32, mu_s: f32) -> vec3<f32> {
    return exp(-extinction_of(optical_lengths_to_top(h, r, r * mu_s, nested_segments())));
}

struct Brute {
    radiance: vec3<f32>,
    transmittance: vec3<f32>,
    // 1 where the ray ends on the ground.
    ground: f32,
}

// n steps of the march plan over the lit piece [t0, t1] of the ray from the eye with
// b = r mu and nu = cos(ray, sun), each integrated as atmosphere/common.wgsl's
// march_step_at with the nested quadrature's sunlight at the step's weighted centre.
fn brute_piece(acc: Brute, eye: Eye, b: f32, nu: f32, t0: f32, t1: f32, n: u32) -> Brute {
    var out = acc;
    if t1 <= t0 {
        return out;
    }
    let phase_r = rayleigh_phase(nu);
    let phase_m = mie_phase(nu);
    let plan = march_plan(n, t0, t1, clamp(-b, t0, t1), eye.h, eye.r, b);
    for (var i = 0u; i < plan.n; i++) {
        let seg = plan_segment(plan, i);
        let s = march_step_at(eye.h, eye.r, b, eye.r * eye.mu_s, nu, seg.x, seg.y);
        let source = (s.rayleigh * phase_r + s.mie * phase_m)
            * sun_transmittance_nested(s.h, s.r, s.mu_s);
        out.radiance += out.transmittance * source;
        out.transmittance *= s.transmittance;
    }
    return out;
}

// Single scattering along `dir` from the eye to distance `reach` (km; clamped to the
// atmosphere): counts.w steps over the parts of the ray outside the planet's shadow (shared
// in proportion to their air where the shadow splits the ray in two), and the shadowed
// part's transmittance by the nested quadrature.
fn brute_march(eye: Eye, dir: vec3<f32>, reach: f32) -> Brute {
    var out = Brute(vec3(0.0), vec3(1.0), 0.0);
    let mu = clamp(dot(dir, eye.up), -1.0, 1.0);
    let b = eye.r * mu;
    let span = atmosphere_span(eye.h, eye.r, b);
    out.ground = span.z;
    let t1 = min(span.y, reach);
    if t1 <= span.x {
        return out;
    }
    let nu = dot(dir, sun.direction.xyz);
    let cut = cut_by_shadow(span.x, t1, shadow_interval(eye.h, eye.r, b, eye.mu_s, nu));
    let steps = lit_steps(cut, atmosphere.counts.w, eye.h, eye.r, b);
    out = brute_piece(out, eye, b, nu, cut.before.x, cut.before.y, steps.x);
    if cut.shade.y > cut.shade.x {
        // The shadowed piece seen from its start: r mu there is b + t.
        let hs = max(height_along(eye.h, eye.r, b, cut.shade.x), 0.0);
        let lengths = optical_lengths(hs, ground_radius() + hs, b + cut.shade.x,
                                      cut.shade.y - cut.shade.x, nested_segments());
        out.transmittance *= exp(-extinction_of(lengths));
    }
    out = brute_piece(out, eye, b, nu, cut.after.x, cut.after.y, steps.y);
    out.radiance *= sun.irradiance.rgb;
    return out;
}

@fragment
fn sky_brute_force_main(in: FullscreenIn) -> @location(0) vec4<f32> {
    let pixel = in.position.xy;
    let size = vec2<f32>(textureDimensions(camera_depth));
    let dir = pixel_ray_dir(pixel, size);
    let eye = sky_view_eye();
    let depth = textureLoad(camera_depth, vec2<i32>(pixel), 0);
    if depth < 1.0 {
        let surface = surface_point(pixel, size, depth);
        let march = brute_march(eye, dir, surface.distance);
        let radiance = textureLoad(scene_radiance, vec2<i32>(pixel), 0).rgb;
        let t_sun = sun_transmittance_nested(surface.h, surface.r, surface.mu_s);
        return vec4(radiance * t_sun * march.transmittance + march.radiance, 1.0);
    }
    let march = brute_march(eye, dir, 1e30);
    var sun = vec3(0.0);
    if in_sun_disc(eye, dir) {
        sun = sun_disc_radiance() * march.transmittance;
    }
    return vec4(march.radiance + sun, 1.0);
}

@fragment
fn sky_dome_brute_force_main(in: FullscreenIn) -> @location(0) vec4<f32> {
    let eye = sky_view_eye();
    let march = brute_march(eye, dome_direction(eye, in.uv), 1e30);
    let grey = select(dot(march.transmittance, vec3(1.0 / 3.0)), 0.0, march.ground == 1.0);
    return vec4(march.radiance, grey);
}
