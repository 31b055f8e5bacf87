@group(0) @binding(0) var ramp_tex: texture_2d<f32>;
@group(0) @binding(1) var<storage, read_write> row_sums: array<f32>;

@compute @workgroup_size(4, 1, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(ramp_tex);
    if (id.x >= size.y) {
        return;
    }
    var sum = 0.0;
    for (var x = 0u; x < size.x; x++) {
        sum += textureLoad(ramp_tex, vec2<u32>(x, id.x), 0).x;
    }
    row_sums[id.x] = sum;
}
