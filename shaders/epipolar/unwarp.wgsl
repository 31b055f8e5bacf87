// Unwarp: one thread per pixel finds its epipolar line (through the epipole and the pixel),
// the two slices either side of it and its position along each, and filters the 2x2
// neighbourhood's shadowed fractions (interpolate.wgsl) bilaterally: bilinear weights times
// (T / max(|dz|, T))^4 with T the threshold times the pixel's own camera z (a relative depth,
// the same at any scene scale), over the samples where it is defined. 1 - fraction times the pixel's
// own unshadowed inscattering is composited over the attenuated scene radiance; a pixel that
// sees no unshadowed light gets none, and one whose defined weight is below the fix-up
// minimum, or that lies next to a point or spot light's epipole, is listed for the fix-up
// pass (list, length, dispatch arguments).
#include "epipolar/unshadowed.wgsl"
#include "epipolar/unwarp_filter.wgsl"

@group(0) @binding(3) var<uniform> medium: Medium;
@group(0) @binding(4) var camera_z: texture_2d<f32>;
@group(0) @binding(5) var slice_end_points: texture_2d<f32>;
@group(0) @binding(6) var epipolar_z: texture_2d<f32>;
@group(0) @binding(7) var interpolated_inscatter: texture_2d<f32>;
@group(0) @binding(8) var scene_radiance: texture_2d<f32>;
@group(0) @binding(9) var scattered: texture_storage_2d<rgba16float, write>;
@group(0) @binding(10) var<storage, read_write> fixup_args: IndirectArgs;
@group(0) @binding(11) var<storage, read_write> fixup_list: array<u32>;
@group(0) @binding(12) var<storage, read_write> fixup_count: atomic<u32>;
@group(0) @binding(13) var point_light_table: texture_2d<f32>;
@group(0) @binding(14) var linear_clamp: sampler;

// Threads per fix-up workgroup (ray_march.wgsl's fix-up entry).
const FIXUP_GROUP_SIZE: u32 = 64u;

@compute @workgroup_size(1)
fn clear_fixup_args_main() {
    atomicStore(&fixup_args.groups, 0u);
    fixup_args.groups_y = 1u;
    fixup_args.groups_z = 1u;
    fixup_args.unused = 0u;
    atomicStore(&fixup_count, 0u);
}

// Pixels whose centre lies within this many pixels of a point or spot light's epipole are
// marched along their own ray (with the ray's own h, as the brute force): their inscattering
// is the 1 / h peak a fraction of a pixel away, which no sample stands for, and a fraction
// borrowed from neighbouring samples times that peak flickers as the slices move. Within 3.5
// pixels, stained glass in front of the light still varies from pixel to pixel faster than
// the converging slices carry it (stained_glass at 160 x 90: RMSE 1.8e-2 at 2.5, 4.1e-3 at
// 3.5); about 40 pixels a frame.
const OWN_MARCH_PIXELS: f32 = 3.5;

// A pixel's view ray, the bilateral sums over its neighbourhood's defined fractions and its
// distance to the epipole in pixels.
struct Neighbourhood {
    ray: ViewRay,
    sum: vec3<f32>,
    total: f32,
    epipole_pixels: f32,
}

fn neighbourhood(id: vec2<u32>) -> Neighbourhood {
    let near = neighbours(id);
    var total = 0.0;
    var sum = vec3(0.0);
    for (var k = 0u; k < 4u; k++) {
        let shadowed = textureLoad(interpolated_inscatter, near.texels[k], 0);
        // Alpha 0: no defined fraction to contribute.
        let w = near.weights[k] * shadowed.w;
        sum += w * shadowed.xyz;
        total += w;
    }
    let pixels = length((near.p - near.epipole) * pixels_per_ndc());
    return Neighbourhood(view_ray(near.p, near.z), sum, total, pixels);
}

// Composites the pixel given its unshadowed inscattering `lit` (the entry points differ only
// in how that is computed), or lists it for the fix-up (as well when `own` says so).
fn composite(id: vec2<u32>, n: Neighbourhood, lit: vec3<f32>, own: bool) {
    let size = vec2<u32>(camera.screen.xy);
    if id.x >= size.x || id.y >= size.y {
        return;
    }
    let background = textureLoad(scene_radiance, id, 0);
    var radiance = background.xyz * transmittance(medium, n.ray.length);
    // Outside the cone (or with no medium in front) there is nothing to add or fix up.
    let sees_light = any(lit > vec3(0.0));
    if sees_light && n.total >= epipolar.thresholds.z && !own {
        radiance += lit * (vec3(1.0) - n.sum / n.total);
    } else if sees_light {
        let index = atomicAdd(&fixup_count, 1u);
        fixup_list[index] = id.y * size.x + id.x;
        if index % FIXUP_GROUP_SIZE == 0u {
            atomicAdd(&fixup_args.groups, 1u);
        }
    }
    textureStore(scattered, id, vec4(radiance, background.w));
}

// Point and spot lights: the unshadowed value comes from the table.
@compute @workgroup_size(8, 8)
fn unwarp_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let n = neighbourhood(id.xy);
    composite(id.xy, n, unshadowed_positional(n.ray), n.epipole_pixels < OWN_MARCH_PIXELS);
}

// A directional light: closed-form unshadowed value, no table bound.
@compute @workgroup_size(8, 8)
fn unwarp_directional_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let n = neighbourhood(id.xy);
    composite(id.xy, n, unshadowed_directional(n.ray), false);
}
