// Directional light pieces of the march core: constant phase angle, no falloff, so the
// integral to infinity is exp(-beta s) and E P_sigma(cos) / beta is applied once.

// The sun has no epipole peak to floor: the fix-up's own ray needs nothing different.
fn use_own_ray() {}

fn to_infinity(ray: ViewRay, s: f32) -> vec3<f32> {
    return transmittance(medium, s);
}

fn light_factor(ray: ViewRay) -> vec3<f32> {
    let cos_theta = dot(ray.dir, -light.direction.xyz);
    // As beta -> 0, (exp(-beta a) - exp(-beta b)) / beta -> b - a.
    let beta = max(medium.extinction.xyz, vec3(1.0e-6));
    return light.radiance.xyz * p_sigma(medium, cos_theta) / beta;
}
