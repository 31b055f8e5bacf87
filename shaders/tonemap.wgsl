// Tone map: linear HDR radiance to the 8-bit back buffer (Reinhard per channel, exposure 1).
// The back buffer is an sRGB format, so its 8 bits are spent perceptually (a linear 8-bit
// target bands visibly in dark shafts). One entry point per source: bindings match by name.

@group(0) @binding(0) var scattered_epipolar: texture_2d<f32>;
@group(0) @binding(1) var scattered_brute: texture_2d<f32>;
@group(0) @binding(2) var scattered_froxel: texture_2d<f32>;
@group(0) @binding(3) var scattered_march: texture_2d<f32>;
@group(0) @binding(4) var sky_radiance: texture_2d<f32>;
@group(0) @binding(5) var sky_brute: texture_2d<f32>;
@group(0) @binding(6) var outdoor_scattered: texture_2d<f32>;
@group(0) @binding(7) var outdoor_brute: texture_2d<f32>;

struct FullscreenIn {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

fn reinhard(hdr: vec3<f32>) -> vec4<f32> {
    let x = max(hdr, vec3(0.0));
    return vec4(x / (vec3(1.0) + x), 1.0);
}

@fragment
fn tonemap_main(in: FullscreenIn) -> @location(0) vec4<f32> {
    return reinhard(textureLoad(scattered_epipolar, vec2<i32>(in.position.xy), 0).rgb);
}

@fragment
fn tonemap_brute_force_main(in: FullscreenIn) -> @location(0) vec4<f32> {
    return reinhard(textureLoad(scattered_brute, vec2<i32>(in.position.xy), 0).rgb);
}

@fragment
fn tonemap_froxel_main(in: FullscreenIn) -> @location(0) vec4<f32> {
    return reinhard(textureLoad(scattered_froxel, vec2<i32>(in.position.xy), 0).rgb);
}

@fragment
fn tonemap_march_main(in: FullscreenIn) -> @location(0) vec4<f32> {
    return reinhard(textureLoad(scattered_march, vec2<i32>(in.position.xy), 0).rgb);
}

@fragment
fn tonemap_sky_main(in: FullscreenIn) -> @location(0) vec4<f32> {
    return reinhard(textureLoad(sky_radiance, vec2<i32>(in.position.xy), 0).rgb);
}

@fragment
fn tonemap_sky_brute_force_main(in: FullscreenIn) -> @location(0) vec4<f32> {
    return reinhard(textureLoad(sky_brute, vec2<i32>(in.position.xy), 0).rgb);
}

@fragment
fn tonemap_outdoor_main(in: FullscreenIn) -> @location(0) vec4<f32> {
    return reinhard(textureLoad(outdoor_scattered, vec2<i32>(in.position.xy), 0).rgb);
}

@fragment
fn tonemap_outdoor_brute_force_main(in: FullscreenIn) -> @location(0) vec4<f32> {
    return reinhard(textureLoad(outdoor_brute, vec2<i32>(in.position.xy), 0).rgb);
}
