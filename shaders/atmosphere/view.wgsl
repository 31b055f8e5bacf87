// The camera and the directions the sky passes look in, from the camera block alone: the
// camera in planet space, a direction's texture coordinates in the sky-view table
// (atmosphere/sky_view.wgsl gives the parameterisation), the surface behind a pixel, the
// sun's disc and the dome's directions. Needs `camera` and `atmosphere`.
#include "atmosphere/common.wgsl"

// The camera in planet space: position (km), unit up, height and radius (held on or above
// the ground), and the sun's zenith cosine there.
struct Eye {
    position: vec3<f32>,
    up: vec3<f32>,
    h: f32,
    r: f32,
    mu_s: f32,
}

fn sky_view_eye() -> Eye {
    let p = planet_position(camera.position.xyz);
    let r0 = length(p);
    var up = vec3(0.0, 1.0, 0.0);
    if r0 > 0.0 {
        up = p / r0;
    }
    let h = max(r0 - ground_radius(), 0.0);
    let mu_s = clamp(dot(up, sun.direction.xyz), -1.0, 1.0);
    return Eye(p, up, h, ground_radius() + h, mu_s);
}

// Texture coordinates of the unit direction `dir` in a sky-view table of `size` texels.
fn sky_view_uv(eye: Eye, dir: vec3<f32>, size: vec2<u32>) -> vec2<f32> {
    let mu = clamp(dot(dir, eye.up), -1.0, 1.0);
    let theta_h = horizon_zenith_angle(eye.h, eye.r);
    // Azimuth from the sun: the angle between the two directions' parts across `up`.
    let across = dir - eye.up * mu;
    let sun_across = sun.direction.xyz - eye.up * eye.mu_s;
    let lengths = length(across) * length(sun_across);
    var cos_phi = 1.0;
    if lengths > 1e-12 {
        cos_phi = clamp(dot(across, sun_across) / lengths, -1.0, 1.0);
    }
    let phi = acos(cos_phi);
    return vec2(unit_to_texture(phi / ATMOSPHERE_PI, size.x),
                sky_view_v(acos(mu), size.y, theta_h));
}

// A pixel's surface: distance from the camera (km), height and radius (on or above the
// ground), the sun's zenith cosine there.
struct Surface {
    distance: f32,
    h: f32,
    r: f32,
    mu_s: f32,
}

fn surface_point(pixel: vec2<f32>, size: vec2<f32>, depth: f32) -> Surface {
    let uv = pixel / size;
    let ndc = vec2(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0);
    let hit = camera.inv_view_proj * vec4(ndc, depth, 1.0);
    let world = hit.xyz / hit.w;
    let p = planet_position(world);
    let r0 = length(p);
    let h = max(r0 - ground_radius(), 0.0);
    let mu_s = clamp(dot(p, sun.direction.xyz) / max(r0, 1e-30), -1.0, 1.0);
    let distance = length(world - camera.position.xyz) * atmosphere.origin.w;
    return Surface(distance, h, ground_radius() + h, mu_s);
}

// Whether `dir` points into the sun's disc with no ground in front of it.
fn in_sun_disc(eye: Eye, dir: vec3<f32>) -> bool {
    return dot(dir, sun.direction.xyz) > atmosphere.radii.w
        && !meets_ground(eye.h, eye.r * dot(dir, eye.up));
}

// The disc's radiance outside the atmosphere: irradiance over its solid angle pi alpha^2.
fn sun_disc_radiance() -> vec3<f32> {
    let alpha = atmosphere.radii.z;
    return sun.irradiance.rgb / (ATMOSPHERE_PI * alpha * alpha);
}

// Direction of the dome texel whose centre is at `uv` = ((i + 0.5) / w, (j + 0.5) / h) of a
// lat-long image (the fullscreen triangle's interpolated uv): azimuth phi = 2 pi u from the
// sun's, elevation e = (pi / 2)(1 - v), about up = the camera's; s = the sun across up
// (world x across up where the sun is within 1e-6 of the zenith or nadir: |sun - up
// (sun . up)| <= 1e-6; world z where up is along world x), side = up x s.
fn dome_direction(eye: Eye, uv: vec2<f32>) -> vec3<f32> {
    let phi = 2.0 * ATMOSPHERE_PI * uv.x;
    let e = 0.5 * ATMOSPHERE_PI * (1.0 - uv.y);
    let up = eye.up;
    let sun = sun.direction.xyz;
    var s = sun - up * dot(sun, up);
    if length(s) <= 1e-6 {
        s = vec3(1.0, 0.0, 0.0) - up * up.x;
        if length(s) <= 1e-6 {
            s = vec3(0.0, 0.0, 1.0) - up * up.z;
        }
    }
    s = normalize(s);
    let side = cross(up, s);
    return cos(e) * (cos(phi) * s + sin(phi) * side) + sin(e) * up;
}
