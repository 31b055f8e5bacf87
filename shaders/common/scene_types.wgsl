// Scene uniform blocks and the primitive storage element; laid out like
// crates/scene/src/uniforms.rs (every vec3 quantity lives in a vec4).

struct Camera {
    view: mat4x4<f32>,
    proj: mat4x4<f32>,
    view_proj: mat4x4<f32>,
    inv_view_proj: mat4x4<f32>,
    // xyz eye, w = 1
    position: vec4<f32>,
    // xyz unit view direction
    forward: vec4<f32>,
    // near, far, tan(fov_y / 2), aspect
    clip: vec4<f32>,
    // width, height, 1 / width, 1 / height
    screen: vec4<f32>,
}

const LIGHT_POINT: u32 = 0u;
const LIGHT_SPOT: u32 = 1u;
const LIGHT_DIRECTIONAL: u32 = 2u;

struct Light {
    view_proj: mat4x4<f32>,
    view: mat4x4<f32>,
    inv_view_proj: mat4x4<f32>,
    // xyz position (shadow-box eye for directional), w = 1 positional, 0 directional
    position: vec4<f32>,
    // xyz unit axis the light points or travels along, w = cos(cone half-angle) or -1
    direction: vec4<f32>,
    // rgb intensity or irradiance times colour, w = shadow-map size
    radiance: vec4<f32>,
    // shadow near, shadow far, 1 / shadow size, point-light table range D
    params: vec4<f32>,
    // x = LIGHT_*, y = 1 with stained glass
    kind: vec4<u32>,
    // x = tan(half field of view) (perspective) or half extent (orthographic)
    frustum: vec4<f32>,
}

const PHASE_ISOTROPIC: u32 = 0u;
const PHASE_HENYEY_GREENSTEIN: u32 = 1u;
const PHASE_CORNETTE_SHANKS: u32 = 2u;

struct Medium {
    // rgb Rayleigh scattering
    rayleigh: vec4<f32>,
    // x Mie scattering, y Mie absorption, z phase g
    mie: vec4<f32>,
    // rgb extinction
    extinction: vec4<f32>,
    // x = PHASE_*
    phase: vec4<u32>,
}

const SHAPE_PLANE: u32 = 0u;
const SHAPE_BOX: u32 = 1u;
const SHAPE_SPHERE: u32 = 2u;
const SHAPE_CYLINDER: u32 = 3u;

struct Primitive {
    // x = SHAPE_*
    kind: vec4<u32>,
    // plane: normal, offset; box: centre; sphere, cylinder: centre, radius
    a: vec4<f32>,
    // box: half size; cylinder: x = half height
    b: vec4<f32>,
    // rgb albedo
    albedo: vec4<f32>,
}

const MAX_GLASS_COLORS: u32 = 8u;

struct Surfaces {
    // x = primitive count, y = 1 with glass, zw = glass tiles across and down
    counts: vec4<u32>,
    // x = ambient factor, y = glass colour count
    ambient: vec4<f32>,
    glass_center: vec4<f32>,
    glass_normal: vec4<f32>,
    // xyz width axis times half width, w = half width
    glass_u: vec4<f32>,
    // xyz height axis times half height, w = half height
    glass_v: vec4<f32>,
    glass_colors: array<vec4<f32>, 8>,
}
