// Several lights in one frame: every light after the first scatters against black radiance,
// so its method's output is its inscattering alone, which these passes add (blend Additive)
// into the first light's output, the frame's one scattered target.
#include "common/light_pass_vs.wgsl"

@group(0) @binding(0) var light_scattered: texture_2d<f32>;

@fragment
fn accumulate_main(in: LightPassIn) -> @location(0) vec4<f32> {
    return vec4(textureLoad(light_scattered, vec2<i32>(in.position.xy), 0).rgb, 0.0);
}

// The black radiance the further lights scatter against.
@fragment
fn black_main(in: LightPassIn) -> @location(0) vec4<f32> {
    return vec4(0.0, 0.0, 0.0, 1.0);
}
