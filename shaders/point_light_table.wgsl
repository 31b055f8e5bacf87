// Point-light table (crates/passes-scatter/src/table.rs, the same algorithm in f32): texel
// (j, i) holds N = exp(beta (a + r)) F(h, theta) / (1 - t), t = tan(theta / 2), smooth in
// the texel coordinates; common/point_light_lookup.wgsl turns it into G(h, a).
// Column j: c = -1 + 2 j / (width - 1), 1 - |t| = (1 - |c|)^3, sign(t) = sign(c).
// Row i: h = D (i / (height - 1))^3, D = light.params.w.
// One workgroup computes the theta-cell integrals of its row once, sums them from the far end
// in shared memory (every texel of the row shares those sums), then each thread integrates
// its texel's partial cell and OWN_CELLS more with the exponent counted from the texel, and
// adds the suffix beyond them scaled by exp(beta (a + r)).
#include "common/medium.wgsl"

@group(0) @binding(0) var<uniform> light: Light;
@group(0) @binding(1) var<uniform> medium: Medium;
@group(0) @binding(2) var point_light_table: texture_storage_2d<rgba32float, write>;

const THREADS: u32 = 256u;
// Two cells per thread.
const CELLS: u32 = 512u;
const PARTIAL_STEPS: u32 = 8u;
const OWN_CELLS: u32 = 8u;

// suffix[k] = integral from cell k to the end of the row; suffix[CELLS] = 0.
var<workgroup> suffix: array<vec4<f32>, 513>;
var<workgroup> partial_sums: array<vec4<f32>, 256>;

// Q(psi): 1 - sin(theta) = (1 - psi)^4 Q(psi) / 16, 1 + sin(theta) = (1 + psi)^4 Q(-psi) / 16.
fn q_poly(psi: f32) -> f32 {
    return 16.0 + psi * (29.0 + psi * (20.0 + psi * 5.0));
}

// exp(min(offset - beta h (tan + sec), 0)) P_sigma(-sin) dtheta/dpsi at psi = 1 - om, with
// sin(theta) the 7th-degree smooth step of psi; algebraic only, because GPU trigonometry is
// too coarse for this table. om keeps its relative precision towards theta = pi/2.
fn row_integrand(beta: vec3<f32>, h: f32, om: f32, offset: vec3<f32>) -> vec3<f32> {
    let psi = 1.0 - om;
    let qp = q_poly(psi);
    let qm = q_poly(-psi);
    let ratio = (2.0 - om) / max(om, 1e-30);
    let k = min(h * ratio * ratio * sqrt(qm / qp), 1e30);
    let p2 = psi * psi;
    let sin_theta = psi * (35.0 + p2 * (-35.0 + p2 * (21.0 - 5.0 * p2))) / 16.0;
    let jacobian = 35.0 * om * (2.0 - om) / sqrt(qp * qm);
    // beta = 0 must not decay: k is clamped so that 0 * k stays 0.
    return exp(min(offset - beta * k, vec3(0.0))) * p_sigma(medium, -sin_theta) * jacobian;
}

// 3-point Gauss-Legendre over psi from 1 - om0 to 1 - om1 (om0 >= om1).
fn cell(beta: vec3<f32>, h: f32, om0: f32, om1: f32, offset: vec3<f32>) -> vec3<f32> {
    let mid = 0.5 * (om0 + om1);
    let half = 0.5 * (om0 - om1);
    let x = 0.774596669241483;
    let sum = row_integrand(beta, h, mid - half * x, offset) * (5.0 / 9.0)
        + row_integrand(beta, h, mid, offset) * (8.0 / 9.0)
        + row_integrand(beta, h, mid + half * x, offset) * (5.0 / 9.0);
    return sum * half;
}

// 1 - psi at cell boundary k.
fn om_at(k: u32) -> f32 {
    return 2.0 - f32(k) * (2.0 / f32(CELLS));
}

// Full relative precision of 1 - |psi| down to about 1e-5.
const PSI_BISECTIONS: u32 = 48u;

// 1 - psi of column coordinate c, by bisection on w = 1 - |psi| of w^4 Q(1 - w) / 16 =
// 1 - |sin theta| = (1 - |t|)^2 / (1 + t^2), 1 - |t| = (1 - |c|)^3.
fn one_minus_psi_of(c: f32) -> f32 {
    let u = 1.0 - abs(c);
    let v = u * u * u;
    let goal = v * v / (1.0 + (1.0 - v) * (1.0 - v));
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
    let w = 0.5 * (lo + hi);
    return select(2.0 - w, w, c >= 0.0);
}

// N at column coordinate c of the row at h (its suffix sums in `suffix`), a + r =
// h (1 + t) / (1 - t) and 1 - t written per sign of c so neither cancels. At theta = pi/2
// (c = 1) N is its limit: 2 P_sigma(-1) through the light (h = 0), else 0.
fn texel_value(beta: vec3<f32>, h: f32, c: f32) -> vec3<f32> {
    let v = pow(1.0 - abs(c), 3.0);
    if c >= 0.0 && v == 0.0 {
        return select(vec3(0.0), 2.0 * p_sigma(medium, -1.0), h == 0.0);
    }
    let one_plus_t = select(v, 2.0 - v, c >= 0.0);
    let one_minus_t = select(2.0 - v, v, c >= 0.0);
    let offset = beta * (h * one_plus_t / one_minus_t);
    let om_a = one_minus_psi_of(c);
    let k = min(u32(max((2.0 - om_a) / (2.0 / f32(CELLS)), 0.0)), CELLS - 1u);
    let step = (om_a - om_at(k + 1u)) / f32(PARTIAL_STEPS);
    var f = vec3(0.0);
    for (var m = 0u; m < PARTIAL_STEPS; m++) {
        let o0 = om_a - f32(m) * step;
        f += cell(beta, h, o0, o0 - step, offset);
    }
    let last = min(k + 1u + OWN_CELLS, CELLS);
    for (var j = k + 1u; j < last; j++) {
        f += cell(beta, h, om_at(j), om_at(j + 1u), offset);
    }
    let rest = suffix[last].xyz;
    f += select(vec3(0.0), exp(offset + log(max(rest, vec3(1e-38)))), rest > vec3(0.0));
    return f / one_minus_t;
}

@compute @workgroup_size(256, 1, 1)
fn point_light_table_main(
    @builtin(workgroup_id) group: vec3<u32>,
    @builtin(local_invocation_index) local: u32,
) {
    let size = textureDimensions(point_light_table);
    let row = group.y;
    let range = light.params.w;
    let rv = f32(row) / f32(max(size.y, 2u) - 1u);
    let h = range * rv * rv * rv;
    let beta = medium.extinction.xyz;

    let k0 = local * 2u;
    let c0 = cell(beta, h, om_at(k0), om_at(k0 + 1u), vec3(0.0));
    let c1 = cell(beta, h, om_at(k0 + 1u), om_at(k0 + 2u), vec3(0.0));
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
    let c = -1.0 + 2.0 * f32(column) / f32(max(size.x, 2u) - 1u);
    textureStore(point_light_table, vec2(column, row), vec4(texel_value(beta, h, c), 1.0));
}
