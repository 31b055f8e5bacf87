@group(0) @binding(0) var<storage, read_write> marks: array<f32, 16>;

@compute @workgroup_size(4)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    marks[id.x] = f32(id.x + 1u);
}
