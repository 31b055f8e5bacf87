@group(0) @binding(0) var pyr: texture_2d<f32>;
@group(0) @binding(1) var stack: texture_2d_array<f32>;
@group(0) @binding(2) var drawn: texture_2d<f32>;
@group(0) @binding(3) var<storage, read_write> gathered: array<f32>;

// Every mip of pyr, every layer of stack, then drawn's mip 1, row by row.
@compute @workgroup_size(1, 1, 1)
fn main() {
    var i = 0u;
    for (var m = 0u; m < textureNumLevels(pyr); m++) {
        let size = textureDimensions(pyr, m);
        for (var y = 0u; y < size.y; y++) {
            for (var x = 0u; x < size.x; x++) {
                gathered[i] = textureLoad(pyr, vec2(x, y), m).x;
                i++;
            }
        }
    }
    for (var k = 0u; k < textureNumLayers(stack); k++) {
        for (var y = 0u; y < 8u; y++) {
            for (var x = 0u; x < 8u; x++) {
                gathered[i] = textureLoad(stack, vec2(x, y), k, 0).x;
                i++;
            }
        }
    }
    for (var y = 0u; y < 4u; y++) {
        for (var x = 0u; x < 4u; x++) {
            gathered[i] = textureLoad(drawn, vec2(x, y), 0).x;
            i++;
        }
    }
}
