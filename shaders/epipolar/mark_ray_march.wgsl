// Ray-march sample marking: a compacted list of valid self-sourced samples
// (slice * N + sample), its length, and the indirect dispatch arguments (groups, 1, 1, 0).
// The ray march reads the length from its own buffer because a pass may access a resource
// only once and it dispatches from the arguments. `clear_march_args_main` runs first.
// Rule: work_list.rs.
#include "epipolar/common.wgsl"

@group(0) @binding(3) var interpolation_source: texture_2d<u32>;
@group(0) @binding(4) var epipolar_z: texture_2d<f32>;
@group(0) @binding(5) var<storage, read_write> march_args: IndirectArgs;
@group(0) @binding(6) var<storage, read_write> march_list: array<u32>;
@group(0) @binding(7) var<storage, read_write> march_count: atomic<u32>;

// Threads per ray-march workgroup (work_list.rs MARCH_GROUP_SIZE).
const MARCH_GROUP_SIZE: u32 = 64u;

@compute @workgroup_size(1)
fn clear_march_args_main() {
    atomicStore(&march_args.groups, 0u);
    march_args.groups_y = 1u;
    march_args.groups_z = 1u;
    march_args.unused = 0u;
    atomicStore(&march_count, 0u);
}

@compute @workgroup_size(64, 1)
fn mark_ray_march_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let samples = epipolar.counts.y;
    if id.x >= samples || id.y >= epipolar.counts.x {
        return;
    }
    let source = textureLoad(interpolation_source, id.xy, 0).x;
    let z = textureLoad(epipolar_z, id.xy, 0).x;
    if !sample_valid(z) || (source & 0xFFFFu) != (source >> 16u) {
        return;
    }
    let index = atomicAdd(&march_count, 1u);
    march_list[index] = id.y * samples + id.x;
    // The first sample of every group of MARCH_GROUP_SIZE adds that group.
    if index % MARCH_GROUP_SIZE == 0u {
        atomicAdd(&march_args.groups, 1u);
    }
}
