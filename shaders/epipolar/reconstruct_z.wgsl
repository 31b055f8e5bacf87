// Camera-space z (positive view depth) from the depth buffer: one thread per pixel. Depth is
// non-linear; z interpolates safely. Depth in [0, 1], 0 at the near plane, 1 at the far.
#include "epipolar/common.wgsl"

@group(0) @binding(3) var camera_depth: texture_depth_2d;
@group(0) @binding(4) var camera_z: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 8)
fn reconstruct_z_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(camera_z);
    if id.x >= size.x || id.y >= size.y {
        return;
    }
    let d = textureLoad(camera_depth, id.xy, 0);
    let near = camera.clip.x;
    let far = camera.clip.y;
    let z = near * far / (far - d * (far - near));
    textureStore(camera_z, id.xy, vec4(z, 0.0, 0.0, 0.0));
}
