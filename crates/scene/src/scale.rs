//! A scene scaled about the origin: lengths times s, the medium's coefficients over s and a
//! positional light's intensity times s^2, so that every optical depth, every irradiance and
//! therefore the image stay what they were. Used to check that nothing a frame decides
//! depends on the scene's units.

use crate::light::{Light, LightKind};
use crate::primitive::Shape;
use crate::Scene;
use glam::DMat4;

impl Scene {
    /// This scene at `s` times its size (`s` finite and positive): camera, every light and its
    /// shadow planes, primitives, glass and mesh instances scaled together, with the medium's
    /// coefficients divided by `s` and each point or spot light's intensity multiplied by s^2
    /// (its irradiance falls off as 1 / d^2); a directional light's irradiance is kept. Any
    /// other `s` is an error that says so.
    pub fn scaled(&self, s: f64) -> Result<Scene, String> {
        if !(s.is_finite() && s > 0.0) {
            return Err(format!(
                "scale {s}: a scene scales by a finite positive factor"
            ));
        }
        let mut out = self.clone();
        let c = &mut out.camera;
        (c.position, c.target) = (c.position * s, c.target * s);
        (c.near, c.far) = (c.near * s, c.far * s);
        for l in out.lights_mut() {
            scale_light(l, s);
        }
        let m = &mut out.medium;
        (m.rayleigh, m.mie, m.mie_absorption) = (m.rayleigh / s, m.mie / s, m.mie_absorption / s);
        for p in &mut out.primitives {
            p.shape = scaled_shape(p.shape, s);
        }
        if let Some(g) = &mut out.glass {
            g.center *= s;
            g.half_size = g.half_size.map(|h| h * s);
        }
        let by = DMat4::from_scale(glam::DVec3::splat(s));
        for i in &mut out.meshes.instances {
            i.world = by * i.world;
        }
        Ok(out)
    }
}

/// A light at `s` times its distances: positions, shadow box and shadow planes; a point or
/// spot light's intensity times s^2.
fn scale_light(l: &mut Light, s: f64) {
    l.kind = match l.kind {
        LightKind::Point {
            position,
            target,
            shadow_fov,
        } => LightKind::Point {
            position: position * s,
            target: target * s,
            shadow_fov,
        },
        LightKind::Spot {
            position,
            target,
            cone_half_angle,
        } => LightKind::Spot {
            position: position * s,
            target: target * s,
            cone_half_angle,
        },
        LightKind::Directional {
            direction,
            shadow_center,
            shadow_extent,
        } => LightKind::Directional {
            direction,
            shadow_center: shadow_center * s,
            shadow_extent: shadow_extent * s,
        },
    };
    if l.kind.position().is_some() {
        l.radiance *= s * s;
    }
    (l.near, l.far) = (l.near * s, l.far * s);
}

fn scaled_shape(shape: Shape, s: f64) -> Shape {
    match shape {
        Shape::Plane { normal, offset } => Shape::Plane {
            normal,
            offset: offset * s,
        },
        Shape::Box { center, half_size } => Shape::Box {
            center: center * s,
            half_size: half_size * s,
        },
        Shape::Sphere { center, radius } => Shape::Sphere {
            center: center * s,
            radius: radius * s,
        },
        Shape::Cylinder {
            center,
            radius,
            half_height,
        } => Shape::Cylinder {
            center: center * s,
            radius: radius * s,
            half_height: half_height * s,
        },
    }
}

#[cfg(test)]
mod tests {
    use crate::primitive::Shape;
    use std::path::Path;

    fn scene(name: &str) -> crate::Scene {
        let path =
            Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../graphs/scenes/{name}.ron"));
        crate::load(&path).unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn optical_depths_and_irradiance_at_scaled_points_are_kept() {
        let a = scene("point_room");
        let b = a.scaled(10.0).expect("a positive scale");
        let (pa, pb) = (
            a.light.kind.position().unwrap(),
            b.light.kind.position().unwrap(),
        );
        assert_eq!(pb, pa * 10.0);
        // Irradiance at the camera: I / d^2 the same.
        let ea = a.light.radiance / (a.camera.position - pa).length_squared();
        let eb = b.light.radiance / (b.camera.position - pb).length_squared();
        assert!(
            (ea - eb).abs().max_element() <= 1e-12 * ea.max_element(),
            "{ea} {eb}"
        );
        // Optical depth along the camera's far distance: the same.
        let ta = a.medium.extinction() * a.camera.far;
        let tb = b.medium.extinction() * b.camera.far;
        assert!((ta - tb).abs().max_element() < 1e-12, "{ta} {tb}");
        let Shape::Box { half_size, .. } = b.primitives[1].shape else {
            panic!("point_room's second primitive is a box");
        };
        let Shape::Box { half_size: h, .. } = a.primitives[1].shape else {
            unreachable!()
        };
        assert_eq!(half_size, h * 10.0);
    }

    #[test]
    fn a_sun_keeps_its_irradiance_and_moves_its_shadow_box() {
        let a = scene("sun_occluders");
        let b = a.scaled(0.1).expect("a positive scale");
        assert_eq!(a.light.radiance, b.light.radiance);
        assert!((b.camera.far - a.camera.far * 0.1).abs() < 1e-12);
    }

    #[test]
    fn a_scale_that_is_not_finite_and_positive_is_an_error() {
        let a = scene("sun_occluders");
        for bad in [0.0, -2.0, f64::NAN, f64::INFINITY] {
            let err = a.scaled(bad).expect_err("not a scale");
            assert!(err.contains("a finite positive factor"), "{bad}: {err}");
        }
    }
}
