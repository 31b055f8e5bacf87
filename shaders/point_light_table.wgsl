// Point-light table G(h, a) (crates/passes-scatter/src/table.rs, the same algorithm in f32).
// Texel (j, i): a_j = -D + (j + 1/2) 2D / width, h_i = (i + 1/2) D / height, D = light.params.w.
// One workgroup computes the theta-cell integrals of its row once, sums them from the far end
// in shared memory (every texel of the row shares those sums), then each thread adds its
// texel's partial cell and stores G = exp(beta a + ln F) / h.
#include "common/medium.wgsl"

@group(0) @binding(0) var<uniform> light: Light;
@group(0) @binding(1) var<uniform> medium: Medium;
@group(0) @binding(2) var point_light_table: texture_storage_2d<rgba32float, write>;

const THREADS: u32 = 256u;
// Two cells per thread.
const CELLS: u32 = 512u;
const PARTIAL_STEPS: u32 = 8u;
const HALF_PI: f32 = 1.5707963267949;

// suffix[k] = integral from cell k to the end of the row; suffix[CELLS] = 0.
var<workgroup> suffix: array<vec4<f32>, 513>;
var<workgroup> partial_sums: array<vec4<f32>, 256>;

// exp(-beta h (tan + sec)) P_sigma(-sin) dtheta/dpsi at psi, theta = pi/2 sin(psi pi/2),
// computed from the pole distance delta so that f32 keeps its precision near +-pi/2.
fn row_integrand(beta: vec3<f32>, h: f32, psi: f32) -> vec3<f32> {
    let q = (1.0 - abs(psi)) * HALF_PI * 0.5;
    let sq = sin(q);
    let delta = PI * sq * sq;
    let half_tan = tan(0.5 * delta);
    var sin_theta = cos(delta);
    var k = h * half_tan;
    if psi >= 0.0 {
        k = h / max(half_tan, 1e-30);
    } else {
        sin_theta = -sin_theta;
    }
    let jacobian = HALF_PI * HALF_PI * sin(2.0 * q);
    // beta = 0 must not decay: 0 * k stays finite because k is clamped above.
    let attenuation = exp(-beta * min(k, 1e30));
    return attenuation * p_sigma(medium, -sin_theta) * jacobian;
}

// 3-point Gauss-Legendre over [p0, p1].
fn cell(beta: vec3<f32>, h: f32, p0: f32, p1: f32) -> vec3<f32> {
    let mid = 0.5 * (p0 + p1);
    let half = 0.5 * (p1 - p0);
    let x = 0.774596669241483;
    let sum = row_integrand(beta, h, mid - half * x) * (5.0 / 9.0)
        + row_integrand(beta, h, mid) * (8.0 / 9.0)
        + row_integrand(beta, h, mid + half * x) * (5.0 / 9.0);
    return sum * half;
}

fn psi_at(k: u32) -> f32 {
    return -1.0 + f32(k) * (2.0 / f32(CELLS));
}

// psi of theta_a = atan(a / h) from the pole distance atan2(h, |a|).
fn psi_of(h: f32, a: f32) -> f32 {
    let delta = atan2(h, abs(a));
    let magnitude = 1.0 - asin(sqrt(delta / PI)) / (0.25 * PI);
    return select(-magnitude, magnitude, a >= 0.0);
}

@compute @workgroup_size(256, 1, 1)
fn point_light_table_main(
    @builtin(workgroup_id) group: vec3<u32>,
    @builtin(local_invocation_index) local: u32,
) {
    let size = textureDimensions(point_light_table);
    let row = group.y;
    let range = light.params.w;
    let h = (f32(row) + 0.5) * range / f32(size.y);
    let beta = medium.extinction.xyz;

    let k0 = local * 2u;
    let c0 = cell(beta, h, psi_at(k0), psi_at(k0 + 1u));
    let c1 = cell(beta, h, psi_at(k0 + 1u), psi_at(k0 + 2u));
    partial_sums[local] = vec4(c0 + c1, 0.0);
    workgroupBarrier();
    // Inclusive suffix scan over the per-thread pairs (Hillis-Steele).
    for (var offset = 1u; offset < THREADS; offset <<= 1u) {
        var v = partial_sums[local];
        if local + offset < THREADS {
            v += partial_sums[local + offset];
        }
        workgroupBarrier();
        partial_sums[local] = v;
        workgroupBarrier();
    }
    var after = vec4(0.0);
    if local + 1u < THREADS {
        after = partial_sums[local + 1u];
    }
    suffix[k0 + 1u] = after + vec4(c1, 0.0);
    suffix[k0] = after + vec4(c0 + c1, 0.0);
    if local == 0u {
        suffix[CELLS] = vec4(0.0);
    }
    workgroupBarrier();

    let column = group.x * THREADS + local;
    if column >= size.x || row >= size.y {
        return;
    }
    let a = -range + (f32(column) + 0.5) * 2.0 * range / f32(size.x);
    let psi_a = psi_of(h, a);
    let k = min(u32((psi_a + 1.0) / (2.0 / f32(CELLS))), CELLS - 1u);
    let step = (psi_at(k + 1u) - psi_a) / f32(PARTIAL_STEPS);
    var f = suffix[k + 1u].xyz;
    for (var m = 0u; m < PARTIAL_STEPS; m++) {
        let p0 = psi_a + f32(m) * step;
        f += cell(beta, h, p0, p0 + step);
    }
    let g = select(vec3(0.0), exp(beta * a + log(max(f, vec3(1e-38)))) / h, f > vec3(0.0));
    textureStore(point_light_table, vec2(column, row), vec4(g, 1.0));
}
