// Rasterised scene passes: the host's meshes (the `scene_meshes` geometry, positions and
// normals, one draw per instance) into the shadow map and into camera depth and shaded
// radiance, shaded exactly as the ray-cast camera pass shades a hit (camera.wgsl's `shade`),
// plus each material's emission. Per-instance data comes from `instances` by instance index.
#include "scene/unshadowed.wgsl"

struct InstanceData {
    world: mat4x4<f32>,
    // inverse transpose of the world matrix's upper 3x3
    normal_world: mat3x3<f32>,
    base_color: vec4<f32>,
    emissive: vec4<f32>,
}

@group(0) @binding(7) var<storage, read> instances: array<InstanceData>;

@vertex
fn shadow_vs(
    @location(0) position: vec3<f32>,
    @builtin(instance_index) instance: u32,
) -> @builtin(position) vec4<f32> {
    return light.view_proj * (instances[instance].world * vec4(position, 1.0));
}

// Depth only: the rasteriser writes it.
@fragment
fn shadow_fs() {}

struct CameraOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) @interpolate(flat) instance: u32,
}

@vertex
fn camera_vs(
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @builtin(instance_index) instance: u32,
) -> CameraOut {
    let data = instances[instance];
    let world = data.world * vec4(position, 1.0);
    var out: CameraOut;
    out.clip = camera.view_proj * world;
    out.world = world.xyz;
    out.normal = data.normal_world * normal;
    out.instance = instance;
    return out;
}

// The rasterised fragment as the ray-cast pass's surface: facing the viewer, the fragment's
// own depth.
fn raster_surface(in: CameraOut) -> Surface {
    let view = in.world - camera.position.xyz;
    let n = normalize(in.normal);
    let facing = select(n, -n, dot(n, view) > 0.0);
    return Surface(true, in.world, facing, instances[in.instance].base_color.xyz, in.clip.z);
}

fn emitted(in: CameraOut) -> vec4<f32> {
    return vec4(instances[in.instance].emissive.xyz, 0.0);
}

@fragment
fn camera_fs(in: CameraOut) -> Shaded {
    var out = shade(raster_surface(in));
    out.color += emitted(in);
    return out;
}

// A light nothing shadows: lit wherever it reaches (the spot cone alone limits it).
@fragment
fn camera_unshadowed_fs(in: CameraOut) -> Shaded {
    var out = shade_unshadowed(raster_surface(in));
    out.color += emitted(in);
    return out;
}
