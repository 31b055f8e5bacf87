// Outdoor unwarp (epipolar_outdoor.ron): each pixel filters its 2x2 neighbourhood of
// epipolar samples bilaterally (unwarp_filter.wgsl) for both the inscattering and the
// transmittance to the camera, then composites the surface (lit by the sunlight reaching it,
// dimmed by the filtered transmittance) or the sky's sun disc (outdoor_composite.wgsl). A
// pixel whose defined weight is below the fix-up minimum is listed for the fix-up march.
#include "epipolar/common.wgsl"
#include "epipolar/unwarp_filter.wgsl"
#include "epipolar/outdoor_ray.wgsl"
#include "epipolar/outdoor_composite.wgsl"

@group(0) @binding(3) var camera_z: texture_2d<f32>;
@group(0) @binding(4) var slice_end_points: texture_2d<f32>;
@group(0) @binding(5) var epipolar_z: texture_2d<f32>;
@group(0) @binding(6) var interpolated_inscatter: texture_2d<f32>;
@group(0) @binding(7) var epipolar_extinction: texture_2d<f32>;
@group(0) @binding(8) var scene_radiance: texture_2d<f32>;
@group(0) @binding(9) var outdoor_scattered: texture_storage_2d<rgba16float, write>;
@group(0) @binding(10) var<storage, read_write> fixup_args: IndirectArgs;
@group(0) @binding(11) var<storage, read_write> fixup_list: array<u32>;
@group(0) @binding(12) var<storage, read_write> fixup_count: atomic<u32>;
@group(0) @binding(13) var<uniform> atmosphere: Atmosphere;
@group(0) @binding(14) var<uniform> sun: Sun;
@group(0) @binding(15) var transmittance_table: texture_2d<f32>;
@group(0) @binding(16) var linear_clamp: sampler;

// Threads per fix-up workgroup (outdoor_march.wgsl's fix-up entry).
const FIXUP_GROUP_SIZE: u32 = 64u;

@compute @workgroup_size(8, 8)
fn unwarp_outdoor_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = vec2<u32>(camera.screen.xy);
    if id.x >= size.x || id.y >= size.y {
        return;
    }
    let near = neighbours(id.xy);
    var total = 0.0;
    var inscatter = vec3(0.0);
    var transmittance = vec3(0.0);
    for (var k = 0u; k < 4u; k++) {
        let value = textureLoad(interpolated_inscatter, near.texels[k], 0);
        let w = near.weights[k] * value.w;
        inscatter += w * value.xyz;
        transmittance += w * textureLoad(epipolar_extinction, near.texels[k], 0).xyz;
        total += w;
    }
    let surface = textureLoad(scene_radiance, id.xy, 0);
    if total < epipolar.thresholds.z {
        let index = atomicAdd(&fixup_count, 1u);
        fixup_list[index] = id.y * size.x + id.x;
        if index % FIXUP_GROUP_SIZE == 0u {
            atomicAdd(&fixup_args.groups, 1u);
        }
        return;
    }
    let ray = outdoor_ray(near.p, near.z);
    let radiance = composite_outdoor(ray, surface.rgb, inscatter / total, transmittance / total);
    textureStore(outdoor_scattered, id.xy, vec4(radiance, surface.w));
}
