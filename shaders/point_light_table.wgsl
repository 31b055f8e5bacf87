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

// suffix[k] = integral from cell k to the end of the row; suffix[CELLS] = 0.
var<workgroup> suffix: array<vec4<f32>, 513>;
var<workgroup> partial_sums: array<vec4<f32>, 256>;

// Q(psi): 1 - sin(theta) = (1 - psi)^4 Q(psi) / 16, 1 + sin(theta) = (1 + psi)^4 Q(-psi) / 16.
fn q_poly(psi: f32) -> f32 {
    return 16.0 + psi * (29.0 + psi * (20.0 + psi * 5.0));
}

// exp(-beta h (tan + sec)) P_sigma(-sin) dtheta/dpsi at psi, with sin(theta) the 7th-degree
// smooth step of psi; algebraic only, because GPU trigonometry is too coarse for this table.
fn row_integrand(beta: vec3<f32>, h: f32, psi: f32) -> vec3<f32> {
    let qp = q_poly(psi);
    let qm = q_poly(-psi);
    let ratio = (1.0 + psi) / max(1.0 - psi, 1e-30);
    let k = min(h * ratio * ratio * sqrt(qm / qp), 1e30);
    let p2 = psi * psi;
    let sin_theta = psi * (35.0 + p2 * (-35.0 + p2 * (21.0 - 5.0 * p2))) / 16.0;
    let jacobian = 35.0 * (1.0 - p2) / sqrt(qp * qm);
    // beta = 0 must not decay: k is clamped so that 0 * k stays 0.
    return exp(-beta * k) * p_sigma(medium, -sin_theta) * jacobian;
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

const PSI_BISECTIONS: u32 = 24u;

// psi with sin(theta(psi)) = a / r, by bisection on w = 1 - |psi| of w^4 Q(1 - w) / 16 =
// h^2 / (r (r + |a|)).
fn psi_of(h: f32, a: f32) -> f32 {
    let r = sqrt(a * a + h * h);
    let goal = h * h / (r * (r + abs(a)));
    var lo = 0.0;
    var hi = 1.0;
    for (var i = 0u; i < PSI_BISECTIONS; i++) {
        let w = 0.5 * (lo + hi);
        let w2 = w * w;
        if w2 * w2 * q_poly(1.0 - w) / 16.0 < goal {
            lo = w;
        } else {
            hi = w;
        }
    }
    let magnitude = 1.0 - 0.5 * (lo + hi);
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
