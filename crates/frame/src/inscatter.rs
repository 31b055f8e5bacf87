//! The inscattering alone, recovered from a frame's readbacks: the scattered radiance minus
//! the surface radiance attenuated along the view ray (the ray length from the camera depth).

use epigraph_resources::Readback;
use epigraph_scene::Scene;

/// Distance along the view ray through a pixel whose clip depth is `depth`: the linear depth
/// over the cosine to the view axis; rays that reach the far plane stop at `far`, as the
/// reference's rays do.
pub(crate) fn ray_length(scene: &Scene, pixel: [u32; 2], screen: [u32; 2], depth: f32) -> f64 {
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
pub(crate) fn inscatter(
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn ray_length_inverts_the_projection_depth() {
        let path =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../graphs/scenes/spot_colonnade.ron");
        let scene = epigraph_scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let (near, far) = (scene.camera.near, scene.camera.far);
        let screen = [64, 36];
        for (pixel, linear) in [([32, 18], 10.0), ([0, 0], 3.0), ([63, 35], 45.0)] {
            // perspective_rh: depth = far / (far - near) * (1 - near / z).
            let depth = (far / (far - near) * (1.0 - near / linear)) as f32;
            let dir = scene
                .camera
                .ray_direction([f64::from(pixel[0]), f64::from(pixel[1])], screen);
            let expected = (linear / dir.dot(scene.camera.forward())).min(far);
            let got = ray_length(&scene, pixel, screen, depth);
            assert!(
                (got - expected).abs() < 1e-4 * expected,
                "{pixel:?}: {got} vs {expected}"
            );
        }
        assert_eq!(ray_length(&scene, [5, 5], screen, 1.0), far);
    }
}
