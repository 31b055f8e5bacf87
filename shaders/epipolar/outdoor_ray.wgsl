// A view ray through a planet's atmosphere for the outdoor epipolar passes: its span in
// kilometres from the camera (to the surface it meets, or for the sky to the top of the
// atmosphere or the planet's ground) and the sunlight at its end. The including shader
// declares `camera` (epipolar/common.wgsl), `atmosphere`, `sun`, `transmittance_table` and
// `linear_clamp`.
#include "atmosphere/transmittance_lookup.wgsl"
#include "atmosphere/view.wgsl"

struct OutdoorRay {
    // World origin and unit direction; km per world unit.
    origin: vec3<f32>,
    dir: vec3<f32>,
    // The eye in planet space and the ray's b = r mu, nu = cos(ray, sun).
    eye: Eye,
    b: f32,
    nu: f32,
    // Span in km from the camera: [0, end]; `sky` where it meets no surface.
    end: f32,
    sky: bool,
    // World distance per km along the ray.
    world_per_km: f32,
}

// The ray towards NDC `ndc` that meets the scene at camera z `z` (world units; the far
// plane's z or more: the sky).
fn outdoor_ray(ndc: vec2<f32>, z: f32) -> OutdoorRay {
    let p = camera.inv_view_proj * vec4(ndc, 0.5, 1.0);
    var ray: OutdoorRay;
    ray.origin = camera.position.xyz;
    ray.dir = normalize(p.xyz / p.w - ray.origin);
    ray.eye = sky_view_eye();
    let mu = clamp(dot(ray.dir, ray.eye.up), -1.0, 1.0);
    ray.b = ray.eye.r * mu;
    ray.nu = dot(ray.dir, sun.direction.xyz);
    ray.world_per_km = 1.0 / atmosphere.origin.w;
    let span = atmosphere_span(ray.eye.h, ray.eye.r, ray.b);
    ray.sky = z >= camera.clip.y * (1.0 - 1.0e-5);
    let along = max(dot(ray.dir, camera.forward.xyz), 1.0e-6);
    let surface = z / along * atmosphere.origin.w;
    ray.end = max(select(min(surface, span.y), span.y, ray.sky), 0.0);
    return ray;
}

// The sunlight reaching the surface at the ray's end (the light's colour there).
fn sun_at_end(ray: OutdoorRay) -> vec3<f32> {
    let h = max(height_along(ray.eye.h, ray.eye.r, ray.b, ray.end), 0.0);
    let r = ground_radius() + h;
    let mu_s = clamp((ray.eye.r * ray.eye.mu_s + ray.end * ray.nu) / r, -1.0, 1.0);
    return transmittance_to_sun(h, r, mu_s);
}
