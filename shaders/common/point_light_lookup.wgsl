// G(h, a) of a point or spot light from the point-light table (shaders/point_light_table.wgsl,
// crates/passes-scatter/src/table.rs): the table holds N = exp(beta (a + r)) F / (1 - t),
// t = tan(theta / 2), theta = atan(a / h), r = sqrt(a^2 + h^2); this applies
// G = exp(-beta r) (1 - t) N / h analytically, so only the smooth N is interpolated.
// The including shader declares `light`, `medium`, `point_light_table` and `linear_clamp`.

// Smallest h divided by, relative to D (a ray through the light).
const TABLE_MIN_H: f32 = 1e-7;

fn point_light_g(h_ray: f32, a: f32) -> vec3<f32> {
    let d = light.params.w;
    let h = max(h_ray, TABLE_MIN_H * d);
    let r = sqrt(a * a + h * h);
    let ra = r + abs(a);
    // 1 - |t|, which does not cancel when |a| >> h.
    let w = h * (ra + h) / (ra * (r + h));
    let c = select(-1.0, 1.0, a >= 0.0) * (1.0 - pow(w, 1.0 / 3.0));
    // Columns at 1 - |t| = (1 - |c|)^3, rows at h = D v^3, edge texels centred on 0 and 1.
    let size = vec2<f32>(textureDimensions(point_light_table));
    let coords = vec2(0.5 * (c + 1.0), pow(h / d, 1.0 / 3.0));
    let uv = (coords * (size - 1.0) + 0.5) / size;
    let n = textureSampleLevel(point_light_table, linear_clamp, uv, 0.0).xyz;
    let one_minus_t = select(2.0 - w, w, a >= 0.0);
    return exp(-medium.extinction.xyz * r) * n * (one_minus_t / h);
}
