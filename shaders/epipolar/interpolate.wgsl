// Interpolation along slices: every valid sample blends the inscattering of its two
// interpolation sources (a ray-marching sample copies its own); invalid samples get zero.
// Near a point or spot light the inscattering falls off as 1 / h (h: the ray's distance to the
// light), about 1 / r in the sample's screen distance r to the epipole, so r times the
// inscattering is what varies linearly between sources there. Rule: interpolate.rs.
#include "epipolar/common.wgsl"

@group(0) @binding(3) var interpolation_source: texture_2d<u32>;
@group(0) @binding(4) var epipolar_z: texture_2d<f32>;
@group(0) @binding(5) var initial_inscatter: texture_2d<f32>;
@group(0) @binding(6) var interpolated_inscatter: texture_storage_2d<rgba16float, write>;
@group(0) @binding(7) var coordinates: texture_2d<f32>;

// Screen distance of a sample to the epipole, in pixels, at least half a pixel; 1 (plain
// linear interpolation) for a directional light, whose inscattering has no 1 / h.
fn falloff_distance(epipole: vec2<f32>, texel: vec2<u32>) -> f32 {
    if light.position.w == 0.0 {
        return 1.0;
    }
    let p = textureLoad(coordinates, texel, 0).xy;
    return max(length((p - epipole) * pixels_per_ndc()), 0.5);
}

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
        let epipole = light_screen_position(light_clip());
        let r = falloff_distance(epipole, id.xy);
        let r_a = falloff_distance(epipole, vec2(left, id.y));
        let r_b = falloff_distance(epipole, vec2(right, id.y));
        value = (a * (r_a * (1.0 - w)) + b * (r_b * w)) / r;
    }
    textureStore(interpolated_inscatter, id.xy, value);
}
