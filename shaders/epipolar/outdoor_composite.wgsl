// The outdoor pixel (unwarp_outdoor.wgsl, the fix-up, the brute force): a surface's
// radiance lit by the sunlight that reaches it and dimmed by the air to the camera, plus the
// inscattering; a sky pixel's inscattering plus the sun's disc seen through the air.
fn composite_outdoor(ray: OutdoorRay, surface: vec3<f32>, inscatter: vec3<f32>,
                     transmittance: vec3<f32>) -> vec3<f32> {
    if !ray.sky {
        return surface * sun_at_end(ray) * transmittance + inscatter;
    }
    var disc = vec3(0.0);
    if in_sun_disc(ray.eye, ray.dir) {
        disc = sun_disc_radiance() * transmittance;
    }
    return inscatter + disc;
}
