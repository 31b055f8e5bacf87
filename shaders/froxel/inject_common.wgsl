// Light injection (docs/methods.md): each cell samples the scattering density at its centre
// (the cell column's central ray at the slice's middle coordinate) times the light's
// visibility there, the glass's colour averaged over the cell's footprint. inject.wgsl includes it with or without the stained-glass colour it
// multiplies by (its COLORED define) and the shadow map (SHADOWED).
@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> light: Light;
@group(0) @binding(2) var<uniform> medium: Medium;
#if SHADOWED
@group(0) @binding(3) var shadow_map: texture_depth_2d;
@group(0) @binding(4) var shadow_compare: sampler_comparison;
#endif
@group(0) @binding(5) var froxel_density: texture_storage_3d<rgba16float, write>;

#include "common/volume_light.wgsl"
#include "froxel/grid.wgsl"

// How many shadow-map texels the cell spans: the longest step from its centre to a
// neighbour's, in light UV, times the map's size.
fn cell_texels(cell: vec3<u32>, slices: f32) -> f32 {
    let c = vec3<f32>(cell) + 0.5;
    let at = volume_shadow_coords(grid_point(c, slices)).xy;
    var most = 0.0;
    for (var axis = 0; axis < 3; axis++) {
        var next = c;
        next[axis] += 1.0;
        most = max(most, length(volume_shadow_coords(grid_point(next, slices)).xy - at));
    }
    return most * light.radiance.w;
}

fn inject(cell: vec3<u32>) {
    let dims = textureDimensions(froxel_density);
    if any(cell >= dims) {
        return;
    }
    let slices = f32(dims.z);
    // The cell's centre, or this frame's jittered point in it.
    let c = vec3<f32>(cell) + 0.5 + sample_offset();
    let dir = pixel_ray_dir(c.xy * TILE, camera.screen.xy);
    let p = camera.position.xyz + dir * depth_to_distance(slice_depth(c.z, slices), dir);
    prepare_cell(cell, slices);
    textureStore(froxel_density, cell, vec4(volume_inscatter(p, dir), 1.0));
}
