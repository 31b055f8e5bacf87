// Scattering of a scene nothing shadows (`shadow_casters` 0), one thread per pixel: the
// attenuated scene radiance plus the unshadowed integral over the pixel's ray, from the march
// core's lit-part lookups (all of the ray, or a spot light's cone interval), with no shadow
// map, trees or epipolar samples. The including file defines the light's pieces, as for the
// ray-march variants.
#include "epipolar/march_core.wgsl"

@group(0) @binding(23) var camera_depth: texture_depth_2d;

fn shaft_color(uv: vec2<f32>) -> vec3<f32> {
    return vec3(1.0);
}

const SKIP_LIT: bool = true;

fn unshadowed_pixel(pixel: vec2<u32>) {
    if pixel.x >= u32(camera.screen.x) || pixel.y >= u32(camera.screen.y) {
        return;
    }
    // Every pixel's value is its own, as the brute force's is.
    use_own_ray();
    let d = textureLoad(camera_depth, pixel, 0);
    let near = camera.clip.x;
    let far = camera.clip.y;
    let ndc = (vec2<f32>(pixel) + vec2(0.5)) * camera.screen.zw * vec2(2.0, -2.0) + vec2(-1.0, 1.0);
    let ray = view_ray(ndc, near * far / (far - d * (far - near)));
    // A segment outside the light's frustum: the whole lit part is "outside".
    var none: LightSegment;
    none.valid = false;
    let background = textureLoad(scene_radiance, pixel, 0);
    let inscatter = light_factor(ray) * outside_part(ray, none);
    let radiance = background.xyz * transmittance(medium, ray.length) + inscatter;
    textureStore(scattered, pixel, vec4(radiance, background.w));
}
