// Light injection (docs/methods.md): each cell samples the scattering density at its centre
// (the cell column's central ray at the slice's middle coordinate) times the light's
// visibility there. inject.wgsl includes it with or without the stained-glass colour it
// multiplies by (its COLORED define).
@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> light: Light;
@group(0) @binding(2) var<uniform> medium: Medium;
@group(0) @binding(3) var shadow_map: texture_depth_2d;
@group(0) @binding(4) var shadow_compare: sampler_comparison;
@group(0) @binding(5) var froxel_density: texture_storage_3d<rgba16float, write>;

#include "common/volume_light.wgsl"
#include "froxel/grid.wgsl"

fn inject(cell: vec3<u32>) {
    let dims = textureDimensions(froxel_density);
    if any(cell >= dims) {
        return;
    }
    let slices = f32(dims.z);
    let dir = cell_ray_dir(cell.xy, camera.screen.xy);
    let z = slice_depth(f32(cell.z) + 0.5, slices);
    let p = camera.position.xyz + dir * depth_to_distance(z, dir);
    textureStore(froxel_density, cell, vec4(volume_inscatter(p, dir), 1.0));
}
