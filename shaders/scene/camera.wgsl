// Camera pass: ray-casts the primitives per pixel, writes camera depth (frag_depth, 0 near,
// 1 far or sky) and linear surface radiance (rgba16float): diffuse albedo / pi times the
// light's irradiance (inverse square and medium extinction from a point or spot light),
// times PCF visibility and the stained glass's colour, plus albedo times the ambient factor.
// The sky is black.
#include "scene/raycast.wgsl"
#include "scene/shadow.wgsl"
#include "common/medium.wgsl"

struct FullscreenIn {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

struct Shaded {
    @location(0) color: vec4<f32>,
    @builtin(frag_depth) depth: f32,
}

// Unit camera ray through a pixel's uv.
fn camera_ray(uv: vec2<f32>) -> vec3<f32> {
    let ndc = vec2(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0);
    let far = camera.inv_view_proj * vec4(ndc, 1.0, 1.0);
    return normalize(far.xyz / far.w - camera.position.xyz);
}

struct Surface {
    hit: bool,
    p: vec3<f32>,
    n: vec3<f32>,
    albedo: vec3<f32>,
    depth: f32,
}

fn camera_surface(uv: vec2<f32>) -> Surface {
    let d = camera_ray(uv);
    let o = camera.position.xyz;
    let h = cast_scene(o, d, 0.0);
    var s = Surface(false, vec3(0.0), vec3(0.0), vec3(0.0), 1.0);
    if h.t >= NO_HIT {
        return s;
    }
    let p = o + d * h.t;
    let clip = camera.view_proj * vec4(p, 1.0);
    let depth = clip.z / clip.w;
    if depth > 1.0 {
        return s;
    }
    s.hit = true;
    s.p = p;
    // Face the viewer (a plane seen from below lights its underside).
    s.n = select(h.normal, -h.normal, dot(h.normal, d) > 0.0);
    s.albedo = primitives[h.index].albedo.xyz;
    s.depth = depth;
    return s;
}

// Irradiance reaching p from the light (no visibility), and the unit direction towards it.
fn irradiance_at(p: vec3<f32>) -> array<vec3<f32>, 2> {
    if light.kind.x == LIGHT_DIRECTIONAL {
        return array(light.radiance.xyz, -light.direction.xyz);
    }
    let to_light = light.position.xyz - p;
    let r = length(to_light);
    return array(light.radiance.xyz * transmittance(medium, r) / (r * r), to_light / r);
}

// Colour of the glass tile on the light's whole ray through p (the pane acts as a gobo, as
// the light-colour texture does).
fn glass_tint(p: vec3<f32>) -> vec3<f32> {
    // Without glass nothing below is read (a read per lane in a fragment stage on lavapipe).
    if surfaces.counts.y == 0u {
        return vec3(1.0);
    }
    let reach = 4.0 * camera.clip.y;
    if light.kind.x == LIGHT_DIRECTIONAL {
        return glass_transmittance(p - light.direction.xyz * reach, p + light.direction.xyz * reach);
    }
    let source = light.position.xyz;
    return glass_transmittance(source, source + normalize(p - source) * reach);
}

// Radiance the light alone reflects off a surface it may shadow (no ambient): what each
// further light of a scene adds.
fn direct_light(s: Surface) -> vec3<f32> {
    let e = irradiance_at(s.p);
    let tint = glass_tint(s.p);
    let cos_n = max(dot(s.n, e[1]), 0.0);
    let v = surface_visibility(s.p, s.n);
    return s.albedo / PI * e[0] * tint * (cos_n * v);
}

fn shade(s: Surface) -> Shaded {
    if !s.hit {
        return Shaded(vec4(0.0, 0.0, 0.0, 1.0), 1.0);
    }
    let ambient = s.albedo * surfaces.ambient.x;
    return Shaded(vec4(direct_light(s) + ambient, 1.0), s.depth);
}

@fragment
fn camera_main(in: FullscreenIn) -> Shaded {
    return shade(camera_surface(in.uv));
}
