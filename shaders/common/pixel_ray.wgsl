// A pixel's view ray from the camera block alone: direction and traced length, as the brute
// force traces it (the including shader declares `camera`).

// Unit direction of the view ray through a pixel position (pixel units, top-left origin) of
// a screen `size` pixels large.
fn pixel_ray_dir(pixel: vec2<f32>, size: vec2<f32>) -> vec3<f32> {
    let uv = pixel / size;
    let ndc = vec2(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0);
    let far = camera.inv_view_proj * vec4(ndc, 1.0, 1.0);
    return normalize(far.xyz / far.w - camera.position.xyz);
}

// Traced length of a pixel's ray (to the surface, at most the far-plane distance) given its
// depth-buffer value, as the brute force traces it.
fn pixel_ray_length(pixel: vec2<f32>, size: vec2<f32>, depth: f32) -> f32 {
    if depth >= 1.0 {
        return camera.clip.y;
    }
    let uv = pixel / size;
    let ndc = vec2(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0);
    let hit = camera.inv_view_proj * vec4(ndc, depth, 1.0);
    return min(length(hit.xyz / hit.w - camera.position.xyz), camera.clip.y);
}
