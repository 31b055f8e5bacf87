//! The inscattering alone, recovered from a frame's readbacks: the scattered radiance minus
//! the surface radiance attenuated along the view ray (the ray length from the camera depth).

use epigraph_resources::Readback;
use epigraph_scene::Scene;

/// Distance along the view ray through a pixel whose clip depth is `depth`: the linear depth
/// over the cosine to the view axis; rays that reach the far plane stop at `far`, as the
/// reference's rays do.
pub fn ray_length(scene: &Scene, pixel: [u32; 2], screen: [u32; 2], depth: f32) -> f64 {
    let c = &scene.camera;
    if depth >= 1.0 {
        return c.far;
    }
    let d = f64::from(depth);
    // Inverse of perspective_rh with depth 0 at near and 1 at far.
    let linear = c.near * c.far / (c.far - d * (c.far - c.near));
    let cos = c
        .ray_direction([f64::from(pixel[0]), f64::from(pixel[1])], screen)
        .dot(c.forward());
    (linear / cos).min(c.far)
}

/// `scattered - radiance * exp(-extinction * length)` per pixel, as a four-channel readback
/// with alpha 1. All three inputs are screen-sized (`depth` one channel, the others four).
pub fn inscatter(
    scene: &Scene,
    scattered: &Readback,
    radiance: &Readback,
    depth: &Readback,
) -> Readback {
    let screen = [scattered.width, scattered.height];
    let extinction = scene.medium.extinction();
    let mut data = Vec::with_capacity(scattered.data.len());
    for y in 0..screen[1] {
        for x in 0..screen[0] {
            let length = ray_length(scene, [x, y], screen, depth.texel(x, y)[0]);
            let s = scattered.texel(x, y);
            let r = radiance.texel(x, y);
            for c in 0..3 {
                let t = (-extinction[c] * length).exp() as f32;
                data.push(s[c] - r[c] * t);
            }
            data.push(1.0);
        }
    }
    Readback {
        width: screen[0],
        height: screen[1],
        layers: 1,
        channels: 4,
        data,
    }
}
