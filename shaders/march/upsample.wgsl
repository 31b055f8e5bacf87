// Depth-aware upsample of the half-resolution march (docs/methods.md): each pixel blends the
// four half-resolution texels around it with bilinear weights, each scaled down by how far
// its traced length is from the pixel's own, so shafts do not bleed across silhouettes; when
// no neighbour is close in depth, the closest one alone is taken.
#include "common/scene_types.wgsl"

@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> medium: Medium;
@group(0) @binding(2) var camera_depth: texture_depth_2d;
@group(0) @binding(3) var scene_radiance: texture_2d<f32>;
@group(0) @binding(4) var march_half: texture_2d<f32>;
@group(0) @binding(5) var scattered: texture_storage_2d<rgba16float, write>;

#include "common/medium.wgsl"
#include "common/pixel_ray.wgsl"

// Relative length difference at which a neighbour's weight falls by e.
const DEPTH_FALLOFF: f32 = 0.02;

@compute @workgroup_size(8, 8, 1)
fn march_upsample_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(scattered);
    if any(id.xy >= size) {
        return;
    }
    let screen = vec2<f32>(size);
    let depth = textureLoad(camera_depth, id.xy, 0);
    let ray_length = pixel_ray_length(vec2<f32>(id.xy) + 0.5, screen, depth);
    // Half texel i holds full pixel 2 i, so pixel p sits at half coordinate p / 2.
    let half_size = vec2<i32>(textureDimensions(march_half));
    let at = vec2<f32>(id.xy) * 0.5;
    let base = vec2<i32>(floor(at));
    let f = at - floor(at);
    var sum = vec3(0.0);
    var total = 0.0;
    var closest = vec3(0.0);
    var closest_diff = 3.0e38;
    for (var k = 0; k < 4; k++) {
        let o = vec2(k & 1, k >> 1u);
        let texel = clamp(base + o, vec2(0), half_size - 1);
        let s = textureLoad(march_half, texel, 0);
        let bilinear = mix(1.0 - f.x, f.x, f32(o.x)) * mix(1.0 - f.y, f.y, f32(o.y));
        let diff = abs(s.w - ray_length) / max(ray_length, 1e-6);
        let w = bilinear * exp(-diff / DEPTH_FALLOFF);
        sum += s.xyz * w;
        total += w;
        if diff < closest_diff {
            closest_diff = diff;
            closest = s.xyz;
        }
    }
    var inscattered = closest;
    if total > 1e-3 {
        inscattered = sum / total;
    }
    var radiance = vec3(0.0);
    if depth < 1.0 {
        radiance = textureLoad(scene_radiance, id.xy, 0).xyz;
    }
    let color = radiance * transmittance(medium, ray_length) + inscattered;
    textureStore(scattered, id.xy, vec4(color, 1.0));
}
