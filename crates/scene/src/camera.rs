//! The validated camera and its matrices (right-handed, Y up, looks down -Z, depth 0 near / 1 far).

use glam::{DMat4, DVec3};

/// A perspective camera, checked on load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Eye position.
    pub position: DVec3,
    /// The point it looks at.
    pub target: DVec3,
    /// World up hint (unit, not parallel to the view direction).
    pub up: DVec3,
    /// Vertical field of view in radians.
    pub fov_y: f64,
    /// Near plane distance.
    pub near: f64,
    /// Far plane distance, also the maximum tracing distance: the file's far plane, clamped to
    /// the medium's reach ([`crate::ranges::tracing_distance`]).
    pub far: f64,
}

impl Camera {
    /// Unit view direction.
    pub fn forward(&self) -> DVec3 {
        (self.target - self.position).normalize()
    }

    /// World -> view (right-handed: the camera looks down -Z).
    pub fn view(&self) -> DMat4 {
        DMat4::look_at_rh(self.position, self.target, self.up)
    }

    /// View -> clip with depth in [0, 1], 0 at the near plane (wgpu convention).
    pub fn projection(&self, aspect: f64) -> DMat4 {
        DMat4::perspective_rh(self.fov_y, aspect, self.near, self.far)
    }

    /// World -> clip.
    pub fn view_projection(&self, aspect: f64) -> DMat4 {
        self.projection(aspect) * self.view()
    }

    /// Unit world direction of the ray through a pixel centre, pixel (0, 0) at the top left.
    pub fn ray_direction(&self, pixel: [f64; 2], size: [u32; 2]) -> DVec3 {
        let ndc_x = (pixel[0] + 0.5) / f64::from(size[0]) * 2.0 - 1.0;
        let ndc_y = 1.0 - (pixel[1] + 0.5) / f64::from(size[1]) * 2.0;
        let aspect = f64::from(size[0]) / f64::from(size[1]);
        let tan = (self.fov_y * 0.5).tan();
        let forward = self.forward();
        let right = forward.cross(self.up).normalize();
        let up = right.cross(forward);
        (forward + right * (ndc_x * tan * aspect) + up * (ndc_y * tan)).normalize()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn camera() -> Camera {
        Camera {
            position: DVec3::new(1.0, 2.0, 10.0),
            target: DVec3::new(0.0, 1.0, 0.0),
            up: DVec3::Y,
            fov_y: 60f64.to_radians(),
            near: 0.5,
            far: 50.0,
        }
    }

    #[test]
    fn near_and_far_points_map_to_depth_zero_and_one() {
        let c = camera();
        let vp = c.view_projection(16.0 / 9.0);
        let near = vp.project_point3(c.position + c.forward() * c.near);
        let far = vp.project_point3(c.position + c.forward() * c.far);
        assert!(near.z.abs() < 1e-12, "near depth {}", near.z);
        assert!((far.z - 1.0).abs() < 1e-12, "far depth {}", far.z);
    }

    #[test]
    fn pixel_rays_project_back_onto_their_pixel_centres() {
        let c = camera();
        let size = [256, 144];
        let vp = c.view_projection(256.0 / 144.0);
        for pixel in [[0.0, 0.0], [255.0, 143.0], [100.0, 20.0]] {
            let p = c.position + c.ray_direction(pixel, size) * 7.0;
            let ndc = vp.project_point3(p);
            let x = (ndc.x + 1.0) * 0.5 * 256.0 - 0.5;
            let y = (1.0 - ndc.y) * 0.5 * 144.0 - 0.5;
            assert!(
                (x - pixel[0]).abs() < 1e-9 && (y - pixel[1]).abs() < 1e-9,
                "{x} {y}"
            );
        }
    }
}
