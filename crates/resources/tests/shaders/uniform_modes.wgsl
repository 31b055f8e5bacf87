// Each of 64 threads sums `count` terms (the loop bound, a branch and an array index all come
// from the uniform block, read in a helper function as well as in the entry point); the
// fragment entry point sums the same for the pixel of its column.
struct Steer {
    count: u32,
    flip: u32,
    scale: f32,
    pad: f32,
    weights: array<vec4<f32>, 4>,
}

@group(0) @binding(0) var<uniform> steer: Steer;
@group(0) @binding(1) var<storage, read_write> sums: array<f32, 64>;

fn term(i: u32, thread: u32) -> f32 {
    let w = steer.weights[(i + thread) % 4u].x;
    if steer.flip != 0u {
        return -w * f32(i);
    }
    return w * f32(i);
}

@compute @workgroup_size(64)
fn main(@builtin(local_invocation_index) thread: u32) {
    var sum = 0.0;
    for (var i = 0u; i < steer.count; i++) {
        sum += term(i, thread);
    }
    sums[thread] = sum * steer.scale;
}

@fragment
fn fragment_main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let thread = u32(position.x);
    var sum = 0.0;
    for (var i = 0u; i < steer.count; i++) {
        sum += term(i, thread);
    }
    return vec4(sum * steer.scale, 0.0, 0.0, 1.0);
}
