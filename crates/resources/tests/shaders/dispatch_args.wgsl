@group(0) @binding(0) var<storage, read_write> args: array<u32, 3>;

@compute @workgroup_size(1)
fn main() {
    args[0] = 3u;
    args[1] = 1u;
    args[2] = 1u;
}
