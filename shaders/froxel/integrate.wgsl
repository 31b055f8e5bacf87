// Front-to-back integration (docs/methods.md): one thread per cell column walks its slices
// from the camera, adding each slice's density integrated analytically over the slice,
// T_k (1 - exp(-beta len_k)) / beta, and dimming T by exp(-beta len_k) after it. Cell k
// stores the inscattering from the camera to the far boundary of slice k (rgb) and the mean
// transmittance there (a); a homogeneous medium needs no more than that per cell.
#include "common/scene_types.wgsl"

@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> medium: Medium;
@group(0) @binding(2) var froxel_density: texture_3d<f32>;
@group(0) @binding(3) var froxel_integrated: texture_storage_3d<rgba16float, write>;

#include "common/medium.wgsl"
#include "froxel/grid.wgsl"

@compute @workgroup_size(8, 8, 1)
fn froxel_integrate_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let dims = textureDimensions(froxel_integrated);
    if any(id.xy >= dims.xy) {
        return;
    }
    let slices = f32(dims.z);
    let dir = cell_ray_dir(id.xy, camera.screen.xy);
    let beta = medium.extinction.xyz;
    var sum = vec3(0.0);
    var trans = vec3(1.0);
    var start = 0.0;
    for (var k = 0u; k < dims.z; k++) {
        let end = depth_to_distance(slice_depth(f32(k + 1u), slices), dir);
        let len = end - start;
        let density = textureLoad(froxel_density, vec3(id.xy, k), 0).xyz;
        sum += trans * density * attenuated_length(beta, 0.0, len);
        trans *= exp(-beta * len);
        textureStore(froxel_integrated, vec3(id.xy, k), vec4(sum, dot(trans, vec3(1.0 / 3.0))));
        start = end;
    }
}
