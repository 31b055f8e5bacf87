// Point and spot light pieces of the march core: the semi-analytic integral to infinity from
// the table G(h, a) (h = light-to-ray distance, a = signed coordinate from the light's
// projection onto the ray), uv = ((a + D) / 2D, h / D).

fn to_infinity(ray: ViewRay, s: f32) -> vec3<f32> {
    let to_light = light.position.xyz - ray.origin;
    let t_light = dot(to_light, ray.dir);
    let h = length(to_light - ray.dir * t_light);
    // The table's range D is the scene's (Light.params.w).
    let d = light.params.w;
    let uv = vec2((s - t_light + d) / (2.0 * d), h / d);
    let g = textureSampleLevel(point_light_table, linear_clamp, uv, 0.0).xyz;
    return transmittance(medium, s) * g;
}

fn light_factor(ray: ViewRay) -> vec3<f32> {
    return light.radiance.xyz;
}
