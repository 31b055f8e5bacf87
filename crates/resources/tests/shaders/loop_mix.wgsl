// mixed = v + the three channels of a short quadrature of a weighted kernel at v = ramp_tex,
// the kernel chosen by `mix.mode.x` (0: constant): a branch steered by a uniform value, as
// a scene's phase function is. `fragment_main` draws the same into a colour target.
struct Mix {
    weights: vec4<f32>,
    mode: vec4<u32>,
}

@group(0) @binding(0) var<uniform> mix: Mix;
@group(0) @binding(1) var ramp_tex: texture_2d<f32>;
@group(0) @binding(2) var mixed: texture_storage_2d<r32float, write>;

fn mixed_at(texel: vec2<u32>) -> f32 {
    let v = textureLoad(ramp_tex, texel, 0).x;
    let s = sample(mix, v) * 0.5 + sample(mix, v + 0.5) + sample(mix, v + 1.0) * 0.5;
    return v + s.x + s.y + s.z;
}

fn kernel(m: Mix, c: f32) -> f32 {
    switch m.mode.x {
        case 1u: {
            let d = max(1.0 + c * c - 0.5 * c, 1e-12);
            return 0.75 / (d * sqrt(d));
        }
        case 2u: {
            let d = max(1.0 + c * c + 0.5 * c, 1e-12);
            return (1.0 + c * c) / (d * sqrt(d));
        }
        default: {
            return 1.0;
        }
    }
}

fn weight(m: Mix, c: f32) -> vec3<f32> {
    return m.weights.xyz * (1.0 + c * c) + vec3(m.weights.w * kernel(m, c));
}

fn sample(m: Mix, x: f32) -> vec3<f32> {
    let q = 16.0 + x * (29.0 + x * (20.0 + x * 5.0));
    let c = x * (35.0 - 35.0 * x * x) / 16.0;
    return exp(-m.weights.xyz * sqrt(q)) * weight(m, -c) * 35.0 / sqrt(q);
}

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    textureStore(mixed, id.xy, vec4(mixed_at(id.xy), 0.0, 0.0, 0.0));
}

@fragment
fn fragment_main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    return vec4(mixed_at(vec2<u32>(position.xy)), 0.0, 0.0, 1.0);
}
