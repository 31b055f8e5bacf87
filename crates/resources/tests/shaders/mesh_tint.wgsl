// Host geometry drawn as is: positions already in clip space, a tint per vertex scaled by the
// instance number (so first_instance is visible in the colour).
struct VsOut {
    @builtin(position) position: vec4<f32>,
    @location(0) tint: vec4<f32>,
}

@vertex
fn vs(
    @location(0) position: vec3<f32>,
    @location(1) tint: vec4<f32>,
    @builtin(instance_index) instance: u32,
) -> VsOut {
    var out: VsOut;
    out.position = vec4<f32>(position, 1.0);
    out.tint = tint * f32(1u + instance);
    return out;
}

@fragment
fn fs(in: VsOut) -> @location(0) vec4<f32> {
    return in.tint;
}
