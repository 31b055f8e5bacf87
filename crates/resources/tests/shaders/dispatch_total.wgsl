@group(0) @binding(0) var<storage, read> marks: array<f32, 16>;
@group(0) @binding(1) var<storage, read_write> total: array<f32, 4>;

@compute @workgroup_size(1)
fn main() {
    var sum = 0.0;
    for (var i = 0u; i < 16u; i++) {
        sum += marks[i];
    }
    total[0] = sum;
}
