// A further light's ray-cast camera pass: each pixel's surface cast again and what this
// light alone reflects off it (shadowed or not), added to the radiance the first light's
// pass wrote. No depth: the first pass wrote it, and the cast finds the same surface.
// Two entries, not one with a flag: the unshadowed one must not bind the shadow map.
#include "scene/unshadowed.wgsl"
#include "common/light_pass_vs.wgsl"

@fragment
fn camera_light_main(in: LightPassIn) -> @location(0) vec4<f32> {
    let s = camera_surface(in.uv);
    if !s.hit {
        return vec4(0.0);
    }
    return vec4(direct_light(s), 0.0);
}

@fragment
fn camera_light_unshadowed_main(in: LightPassIn) -> @location(0) vec4<f32> {
    let s = camera_surface(in.uv);
    if !s.hit {
        return vec4(0.0);
    }
    return vec4(direct_unshadowed(s), 0.0);
}
