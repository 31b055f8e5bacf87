#include "lib/ramp.wgsl"

@group(0) @binding(0) var f_r32: texture_storage_2d<r32float, write>;
@group(0) @binding(1) var f_rg32: texture_storage_2d<rg32float, write>;
@group(0) @binding(2) var f_rgba32: texture_storage_2d<rgba32float, write>;
@group(0) @binding(3) var f_rgba16: texture_storage_2d<rgba16float, write>;
@group(0) @binding(4) var f_r32u: texture_storage_2d<r32uint, write>;
@group(0) @binding(5) var f_rgba8: texture_storage_2d<rgba8unorm, write>;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let p = id.xy;
    let x = f32(p.x);
    let y = f32(p.y);
    textureStore(f_r32, p, vec4<f32>(ramp(p), 0.0, 0.0, 0.0));
    textureStore(f_rg32, p, vec4<f32>(x, y, 0.0, 0.0));
    textureStore(f_rgba32, p, vec4<f32>(x, y, 1.5, -2.0));
    textureStore(f_rgba16, p, vec4<f32>(x * 0.5, y * 0.25, 1024.0, -3.0));
    textureStore(f_r32u, p, vec4<u32>(p.x * 7u + p.y * 1000u, 0u, 0u, 0u));
    textureStore(f_rgba8, p, vec4<f32>(x * 17.0 / 255.0, y * 17.0 / 255.0, 1.0, 0.0));
}
