@group(0) @binding(0) var ramp2: texture_2d<f32>;
@group(0) @binding(1) var shadow: texture_depth_2d;
@group(0) @binding(2) var linear_clamp: sampler;
@group(0) @binding(3) var point_clamp: sampler;
@group(0) @binding(4) var shadow_compare: sampler_comparison;
@group(0) @binding(5) var<storage, read_write> results: array<f32, 8>;

@compute @workgroup_size(1)
fn main() {
    results[0] = textureSampleLevel(ramp2, linear_clamp, vec2<f32>(0.5, 0.5), 0.0).x;
    results[1] = textureSampleLevel(ramp2, point_clamp, vec2<f32>(0.6, 0.5), 0.0).x;
    results[2] = textureSampleLevel(ramp2, linear_clamp, vec2<f32>(-1.0, 0.5), 0.0).x;
    results[3] = textureSampleCompareLevel(shadow, shadow_compare, vec2<f32>(0.5, 0.5), 0.5);
    results[4] = textureSampleCompareLevel(shadow, shadow_compare, vec2<f32>(1.5, 0.5), 0.5);
}
