// The froxel grid (docs/methods.md): cells TILE x TILE pixels across the camera frustum,
// `slices` deep in view depth with exponential spacing from the near to the far plane.
// Slice coordinate t in [0, slices]: boundary k >= 1 sits at near (far / near)^(k / slices);
// the first slice reaches from the camera (t = 0) to boundary 1, linearly in depth.

#include "common/pixel_ray.wgsl"

// Cell size in pixels (the graph's `froxel.tile`).
override TILE: f32 = 16.0;

// View depth at slice coordinate t of a grid `slices` deep.
fn slice_depth(t: f32, slices: f32) -> f32 {
    let near = camera.clip.x;
    let ratio = camera.clip.y / near;
    let first = near * pow(ratio, 1.0 / slices);
    if t < 1.0 {
        return t * first;
    }
    return near * pow(ratio, t / slices);
}

// Slice coordinate of view depth z (the inverse of slice_depth).
fn depth_slice(z: f32, slices: f32) -> f32 {
    let near = camera.clip.x;
    let ratio = camera.clip.y / near;
    let first = near * pow(ratio, 1.0 / slices);
    if z < first {
        return max(z, 0.0) / first;
    }
    return slices * log(z / near) / log(ratio);
}

// Unit direction of the ray through the centre of cell column `cell` (screen in pixels).
fn cell_ray_dir(cell: vec2<u32>, screen: vec2<f32>) -> vec3<f32> {
    return pixel_ray_dir((vec2<f32>(cell) + 0.5) * TILE, screen);
}

// Distance along a ray of direction dir to view depth z.
fn depth_to_distance(z: f32, dir: vec3<f32>) -> f32 {
    return z / max(dot(dir, camera.forward.xyz), 1e-4);
}

// World position at grid coordinate c (cell centres at half-integers) of a grid `slices`
// deep.
fn grid_point(c: vec3<f32>, slices: f32) -> vec3<f32> {
    let dir = pixel_ray_dir(c.xy * TILE, camera.screen.xy);
    return camera.position.xyz + dir * depth_to_distance(slice_depth(c.z, slices), dir);
}
