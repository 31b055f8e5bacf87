// Rasterised scene passes: the host's meshes (the `scene_meshes` geometry, positions,
// normals and base-colour texture coordinates, one draw per instance) into the shadow map
// and into camera depth and shaded radiance, shaded exactly as the ray-cast camera pass
// shades a hit (camera.wgsl's `shade`), plus each material's emission. Per-instance data
// comes from `instances` by instance index; the base colour is the material's factor times
// a texel of its layer of `base_colors` (layer 0 is white), and a masked material's
// fragments below its alpha cutoff are discarded in both passes. Blended materials are drawn
// by the `*_blend_fs` entries after the opaque ones, blended by alpha over them. Shadow
// casters without a cutoff draw with `shadow_solid_fs`, the masked ones after them with
// `shadow_fs`.
// `cascade_shadow_vs` draws the casters into layer CASCADE of the sun's cascaded shadow map.
#include "scene/unshadowed.wgsl"
#include "common/cascades_types.wgsl"

struct InstanceData {
    world: mat4x4<f32>,
    // inverse transpose of the world matrix's upper 3x3
    normal_world: mat3x3<f32>,
    // factor RGB, alpha
    base_color: vec4<f32>,
    emissive: vec4<f32>,
    // texture layer, alpha cutoff (0: nothing cut), 1 when blended, unused
    surface: vec4<f32>,
}

@group(0) @binding(7) var<storage, read> instances: array<InstanceData>;
@group(0) @binding(8) var base_colors: texture_2d_array<f32>;
@group(0) @binding(9) var linear_clamp: sampler;
@group(0) @binding(10) var<uniform> cascades: Cascades;

// The cascade a `cascade_shadow_vs` pass draws (its layer of the cascaded map).
override CASCADE: u32 = 0u;

// Factor x texel of the texture layer `surface.x`; the texture repeats (fract), filtered
// within one period.
fn base_color(factor: vec4<f32>, surface: vec4<f32>, uv: vec2<f32>) -> vec4<f32> {
    let texel = textureSampleLevel(base_colors, linear_clamp, fract(uv), i32(surface.x), 0.0);
    return factor * texel;
}

// A masked material's fragment below its cutoff (`surface.y`) is no surface.
fn cut(surface: vec4<f32>, alpha: f32) {
    if alpha < surface.y {
        discard;
    }
}

// The instance's material reaches the fragments as flat inputs, which the vertex stage reads
// once per vertex (a fragment stage reads storage lane by lane on lavapipe).
struct ShadowOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
    @location(1) @interpolate(flat) factor: vec4<f32>,
    @location(2) @interpolate(flat) surface: vec4<f32>,
}

@vertex
fn shadow_vs(
    @location(0) position: vec3<f32>,
    @location(2) texcoord: vec2<f32>,
    @builtin(instance_index) instance: u32,
) -> ShadowOut {
    let data = instances[instance];
    var out: ShadowOut;
    out.clip = light.view_proj * (data.world * vec4(position, 1.0));
    out.uv = texcoord;
    out.factor = data.base_color;
    out.surface = data.surface;
    return out;
}

@vertex
fn cascade_shadow_vs(
    @location(0) position: vec3<f32>,
    @location(2) texcoord: vec2<f32>,
    @builtin(instance_index) instance: u32,
) -> ShadowOut {
    let data = instances[instance];
    var out: ShadowOut;
    out.clip = cascades.world_to_shadow[CASCADE] * (data.world * vec4(position, 1.0));
    out.uv = texcoord;
    out.factor = data.base_color;
    out.surface = data.surface;
    return out;
}

// Depth only (the rasteriser writes it), where the mask keeps the surface.
@fragment
fn shadow_fs(in: ShadowOut) {
    cut(in.surface, base_color(in.factor, in.surface, in.uv).a);
}

// Depth only for casters without a cutoff: no discard, so the depth test runs before any
// fragment work and nothing is read.
@fragment
fn shadow_solid_fs() {}

struct CameraOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
    @location(3) @interpolate(flat) factor: vec4<f32>,
    @location(4) @interpolate(flat) surface: vec4<f32>,
    @location(5) @interpolate(flat) emissive: vec3<f32>,
}

@vertex
fn camera_vs(
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) texcoord: vec2<f32>,
    @builtin(instance_index) instance: u32,
) -> CameraOut {
    let data = instances[instance];
    let world = data.world * vec4(position, 1.0);
    var out: CameraOut;
    out.clip = camera.view_proj * world;
    out.world = world.xyz;
    out.normal = data.normal_world * normal;
    out.uv = texcoord;
    out.factor = data.base_color;
    out.surface = data.surface;
    out.emissive = data.emissive.xyz;
    return out;
}

// The rasterised fragment as the ray-cast pass's surface: facing the viewer, the fragment's
// own depth, the textured base colour (cut by the mask).
fn raster_surface(in: CameraOut) -> Surface {
    let view = in.world - camera.position.xyz;
    let n = normalize(in.normal);
    let facing = select(n, -n, dot(n, view) > 0.0);
    let color = base_color(in.factor, in.surface, in.uv);
    cut(in.surface, color.a);
    return Surface(true, in.world, facing, color.xyz, in.clip.z);
}

fn emitted(in: CameraOut) -> vec4<f32> {
    return vec4(in.emissive, 0.0);
}

@fragment
fn camera_fs(in: CameraOut) -> Shaded {
    var out = shade(raster_surface(in));
    out.color += emitted(in);
    return out;
}

// A blended material's fragment: its shaded colour and alpha, over what the opaque draws
// left (the pass blends by alpha and writes no depth).
@fragment
fn camera_blend_fs(in: CameraOut) -> @location(0) vec4<f32> {
    let shaded = shade(raster_surface(in));
    let alpha = base_color(in.factor, in.surface, in.uv).a;
    return vec4(shaded.color.xyz + emitted(in).xyz, alpha);
}

@fragment
fn camera_unshadowed_blend_fs(in: CameraOut) -> @location(0) vec4<f32> {
    let shaded = shade_unshadowed(raster_surface(in));
    let alpha = base_color(in.factor, in.surface, in.uv).a;
    return vec4(shaded.color.xyz + emitted(in).xyz, alpha);
}

// A light nothing shadows: lit wherever it reaches (the spot cone alone limits it).
@fragment
fn camera_unshadowed_fs(in: CameraOut) -> Shaded {
    var out = shade_unshadowed(raster_surface(in));
    out.color += emitted(in);
    return out;
}

// A further light of the scene: what it alone reflects off the opaque surface the first
// light's pass left in depth (drawn again, depth equal, added to the radiance).
@fragment
fn camera_light_fs(in: CameraOut) -> @location(0) vec4<f32> {
    return vec4(direct_light(raster_surface(in)), 0.0);
}

@fragment
fn camera_light_unshadowed_fs(in: CameraOut) -> @location(0) vec4<f32> {
    return vec4(direct_unshadowed(raster_surface(in)), 0.0);
}
