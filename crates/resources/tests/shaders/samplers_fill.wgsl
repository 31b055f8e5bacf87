@group(0) @binding(0) var ramp2: texture_storage_2d<rgba16float, write>;

@compute @workgroup_size(1)
fn main() {
    textureStore(ramp2, vec2<u32>(0u, 0u), vec4<f32>(0.0));
    textureStore(ramp2, vec2<u32>(1u, 0u), vec4<f32>(1.0));
}
