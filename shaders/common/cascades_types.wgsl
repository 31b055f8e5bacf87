// Cascaded shadow maps of the sun; laid out like CascadesUniform in
// crates/scene/src/cascades.rs. Unused cascades are zero.

const MAX_CASCADES: u32 = 8u;

struct Cascades {
    // world -> cascade clip: NDC xy in [-1, 1], depth in [0, 1] with 0 on the sun side
    world_to_shadow: array<mat4x4<f32>, 8>,
    // view depth where the cascade starts, where it ends (along the camera's forward axis),
    // world size of one shadow texel, depth span of its light box (world units)
    ranges: array<vec4<f32>, 8>,
    // cascade count, first cascade the ray march walks, shadow-map size in texels, 0
    counts: vec4<u32>,
}
