// Interpolation along slices: every valid sample blends the inscattering of its two
// interpolation sources (a ray-marching sample copies its own); invalid samples get zero.
#include "epipolar/common.wgsl"

@group(0) @binding(3) var interpolation_source: texture_2d<u32>;
@group(0) @binding(4) var epipolar_z: texture_2d<f32>;
@group(0) @binding(5) var initial_inscatter: texture_2d<f32>;
@group(0) @binding(6) var interpolated_inscatter: texture_storage_2d<rgba16float, write>;

@compute @workgroup_size(64, 1)
fn interpolate_main(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.x >= epipolar.counts.y || id.y >= epipolar.counts.x {
        return;
    }
    var value = vec4(0.0);
    if sample_valid(textureLoad(epipolar_z, id.xy, 0).x) {
        let source = textureLoad(interpolation_source, id.xy, 0).x;
        let left = source & 0xFFFFu;
        let right = source >> 16u;
        let a = textureLoad(initial_inscatter, vec2(left, id.y), 0);
        let b = textureLoad(initial_inscatter, vec2(right, id.y), 0);
        var w = 0.0;
        if right > left {
            w = f32(id.x - left) / f32(right - left);
        }
        value = a * (1.0 - w) + b * w;
    }
    textureStore(interpolated_inscatter, id.xy, value);
}
