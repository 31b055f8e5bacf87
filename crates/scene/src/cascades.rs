//! Cascaded shadow maps for a directional light (the sun): the camera's view range is split
//! into slices ([`split_depths`]), each slice gets an orthographic light box around its bounding
//! sphere ([`cascades`]), and the boxes go to the GPU as one uniform block ([`CascadesUniform`],
//! WGSL `Cascades` in `shaders/common/cascades_types.wgsl`).
//!
//! The light view is built from the light direction alone (eye at the world origin), so moving
//! or turning the camera never rotates the shadow map; each box's centre is snapped to whole
//! texels in that space and its size depends only on the camera's lens and split depths, so a
//! moving camera does not make shadow edges crawl. Shadow depth is 0 at a box's sun-side plane
//! and 1 at its far plane: a point is lit when its depth is <= the stored depth.

use crate::camera::Camera;
use crate::light::{up_hint, LightKind};
use crate::scene::Scene;
use bytemuck::{Pod, Zeroable};
use glam::{DMat4, DVec3};

/// The most cascades a [`CascadesUniform`] holds.
pub const MAX_CASCADES: usize = 8;

/// WGSL `Cascades`: every cascade's matrix and ranges. Unused cascades are zero.
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub struct CascadesUniform {
    /// World -> cascade clip, column-major (glam's `to_cols_array_2d`): NDC x, y in [-1, 1]
    /// and depth in [0, 1], 0 on the sun side.
    pub world_to_shadow: [[[f32; 4]; 4]; MAX_CASCADES],
    /// Per cascade: x = view depth where it starts, y = where it ends (view depth = distance
    /// along the camera's forward axis, world units), z = world size of one shadow texel,
    /// w = depth span of its light box in world units.
    pub ranges: [[f32; 4]; MAX_CASCADES],
    /// x = cascade count, y = first cascade the ray march walks, z = shadow-map size in
    /// texels, w = 0.
    pub counts: [u32; 4],
}

/// How to split the view and size the cascades.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CascadeSettings {
    /// Number of cascades, 1 to [`MAX_CASCADES`].
    pub count: u32,
    /// First cascade the ray march walks (below `count`); the ones before it still shadow
    /// surfaces.
    pub first: u32,
    /// Width and height of each cascade's shadow map in texels (at least 1).
    pub size: u32,
    /// Blend between uniform (0) and logarithmic (1) split depths, in [0, 1].
    pub lambda: f64,
    /// Farthest view depth the cascades cover, capped by the camera's far plane
    /// (`f64::INFINITY`: the far plane itself); must exceed the camera's near plane.
    pub reach: f64,
    /// World distance each light box reaches beyond its slice's bounding sphere towards the
    /// sun, so casters outside the slice still shadow it; 0 derives it as twice the sphere's
    /// radius.
    pub caster_margin: f64,
}

impl Default for CascadeSettings {
    fn default() -> Self {
        CascadeSettings {
            count: 4,
            first: 0,
            size: 1024,
            lambda: 0.95,
            reach: f64::INFINITY,
            caster_margin: 0.0,
        }
    }
}

/// One cascade: a slice of the camera frustum and the light box that shadows it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cascade {
    /// View depth where the slice starts (the camera's near plane for cascade 0).
    pub near: f64,
    /// View depth where the slice ends.
    pub far: f64,
    /// World -> cascade clip: NDC x, y in [-1, 1], depth in [0, 1] with 0 on the sun side.
    pub view_proj: DMat4,
    /// World size of one shadow texel (`2 * radius / size`).
    pub texel: f64,
    /// Centre of the slice's bounding sphere, on the camera's forward axis (before snapping).
    pub center: DVec3,
    /// Half width of the light box: the slice's bounding sphere radius, padded by
    /// `size / (size - 1)` so the sphere stays inside the box after its centre snaps to a
    /// texel. The sphere `(center, radius)` contains the whole slice.
    pub radius: f64,
    /// Depth of the light box in world units (far plane minus near plane).
    pub depth_span: f64,
}

/// `count + 1` view depths from `near` to `far` (both exact): `lambda` times the logarithmic
/// split `near * (far / near)^(i / count)` plus `1 - lambda` times the uniform one. A `count`
/// of 0 is taken as 1.
pub fn split_depths(near: f64, far: f64, count: u32, lambda: f64) -> Vec<f64> {
    let n = count.max(1);
    (0..=n)
        .map(|i| {
            if i == 0 {
                return near;
            }
            if i == n {
                return far;
            }
            let t = f64::from(i) / f64::from(n);
            let log = near * (far / near).powf(t);
            let uniform = near + (far - near) * t;
            lambda * log + (1.0 - lambda) * uniform
        })
        .collect()
}

/// World -> light view of every cascade: eye at the origin looking along `light_dir` (unit),
/// independent of the camera.
pub fn light_view(light_dir: DVec3) -> DMat4 {
    DMat4::look_at_rh(DVec3::ZERO, light_dir, up_hint(light_dir))
}

/// The 8 world-space corners of the camera frustum between view depths `near` and `far`:
/// the four at `near` (bottom left, bottom right, top left, top right), then the four at `far`.
pub fn slice_corners(camera: &Camera, aspect: f64, near: f64, far: f64) -> [DVec3; 8] {
    let tan = (camera.fov_y * 0.5).tan();
    let forward = camera.forward();
    let right = forward.cross(camera.up).normalize();
    let up = right.cross(forward);
    let mut corners = [DVec3::ZERO; 8];
    for (k, z) in [near, far].into_iter().enumerate() {
        for (j, (sx, sy)) in [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)]
            .into_iter()
            .enumerate()
        {
            corners[k * 4 + j] = camera.position
                + forward * z
                + right * (sx * z * tan * aspect)
                + up * (sy * z * tan);
        }
    }
    corners
}

/// View depth of the centre and the radius of the smallest sphere centred on the forward axis
/// that holds the frustum slice [near, far], whose corners lie `spread * depth` off the axis.
///
/// A centre at depth c is `(c - n)^2 + (n s)^2` (squared) from the near corners and
/// `(f - c)^2 + (f s)^2` from the far ones; equal when `c = (f + n)(1 + s^2) / 2`, which
/// minimises the larger of the two. Past `f` the far corners' circle alone bounds the slice,
/// so c is clamped to `f` (the near corners are then inside: `s^2 (f + n) >= f - n`).
fn bounding_sphere(near: f64, far: f64, spread: f64) -> (f64, f64) {
    let s2 = spread * spread;
    let c = ((far + near) * (1.0 + s2) * 0.5).min(far);
    let to_near = ((c - near).powi(2) + near * near * s2).sqrt();
    let to_far = ((far - c).powi(2) + far * far * s2).sqrt();
    (c, to_near.max(to_far))
}

fn check(settings: &CascadeSettings, near: f64) -> Result<(), String> {
    let s = settings;
    if s.count == 0 || s.count as usize > MAX_CASCADES {
        return Err(format!(
            "cascade count {} is outside 1..={MAX_CASCADES}",
            s.count
        ));
    }
    if s.first >= s.count {
        return Err(format!(
            "first cascade {} is not below the cascade count {}",
            s.first, s.count
        ));
    }
    if s.size == 0 {
        return Err("cascade shadow-map size 0 is below 1".to_owned());
    }
    if !(0.0..=1.0).contains(&s.lambda) {
        return Err(format!("cascade lambda {} is outside [0, 1]", s.lambda));
    }
    if s.reach.is_nan() || s.reach <= near {
        return Err(format!(
            "cascade reach {} is not beyond the camera's near plane {near}",
            s.reach
        ));
    }
    if !(s.caster_margin >= 0.0 && s.caster_margin.is_finite()) {
        return Err(format!(
            "cascade caster margin {} is not a finite value >= 0",
            s.caster_margin
        ));
    }
    Ok(())
}

/// The cascades of a camera (with `aspect` = width / height) for sunlight travelling along
/// `light_dir`, covering view depths from the camera's near plane to `settings.reach` (at most
/// its far plane). The bounding spheres of cascade 0 and of the first marched cascade
/// (`settings.first`) start at the eye, so both hold the camera itself: the ray march starts
/// its rays there.
pub fn cascades(
    camera: &Camera,
    aspect: f64,
    light_dir: DVec3,
    settings: &CascadeSettings,
) -> Result<Vec<Cascade>, String> {
    check(settings, camera.near)?;
    if !(aspect > 0.0 && aspect.is_finite()) {
        return Err(format!("aspect ratio {aspect} is not a positive number"));
    }
    let dir = light_dir.try_normalize().ok_or_else(|| {
        format!("light direction {light_dir} has no direction (zero or not finite)")
    })?;
    let cover = settings.reach.min(camera.far);
    let splits = split_depths(camera.near, cover, settings.count, settings.lambda);
    let tan = (camera.fov_y * 0.5).tan();
    // Corners at view depth z lie z * spread from the forward axis.
    let spread = tan * (1.0 + aspect * aspect).sqrt();
    let forward = camera.forward();
    let view = light_view(dir);
    let size = f64::from(settings.size);
    let out = splits
        .windows(2)
        .enumerate()
        .map(|(i, w)| {
            let (near, far) = (w[0], w[1]);
            // From the eye for cascade 0 and the first marched one: their boxes hold the camera.
            let sphere_near = if i == 0 || i == settings.first as usize {
                0.0
            } else {
                near
            };
            let (depth, sphere) = bounding_sphere(sphere_near, far, spread);
            // Snapping moves the centre by up to half a texel: pad so the sphere still fits.
            let radius = if settings.size > 1 {
                sphere * size / (size - 1.0)
            } else {
                sphere
            };
            let texel = 2.0 * radius / size;
            let center = camera.position + forward * depth;
            let lc = view.transform_point3(center);
            let (x, y) = if settings.size > 1 {
                (
                    (lc.x / texel).round() * texel,
                    (lc.y / texel).round() * texel,
                )
            } else {
                (lc.x, lc.y)
            };
            let margin = if settings.caster_margin > 0.0 {
                settings.caster_margin
            } else {
                2.0 * radius
            };
            // The light looks down -Z, so the sun side has the larger view z.
            let z_near = -(lc.z + radius + margin);
            let z_far = -(lc.z - radius);
            let proj = DMat4::orthographic_rh(
                x - radius,
                x + radius,
                y - radius,
                y + radius,
                z_near,
                z_far,
            );
            Cascade {
                near,
                far,
                view_proj: proj * view,
                texel,
                center,
                radius,
                depth_span: z_far - z_near,
            }
        })
        .collect();
    Ok(out)
}

/// The uniform block of `cascades` (1 to [`MAX_CASCADES`]), with the ray march starting at
/// cascade `first` and shadow maps of `size` texels.
pub fn cascades_uniform(
    cascades: &[Cascade],
    first: u32,
    size: u32,
) -> Result<CascadesUniform, String> {
    let count = cascades.len();
    if count == 0 || count > MAX_CASCADES {
        return Err(format!(
            "cascade count {count} is outside 1..={MAX_CASCADES}"
        ));
    }
    if first as usize >= count {
        return Err(format!(
            "first cascade {first} is not below the cascade count {count}"
        ));
    }
    if size == 0 {
        return Err("cascade shadow-map size 0 is below 1".to_owned());
    }
    let mut u = CascadesUniform::zeroed();
    for (i, c) in cascades.iter().enumerate() {
        u.world_to_shadow[i] = c.view_proj.as_mat4().to_cols_array_2d();
        u.ranges[i] = [
            c.near as f32,
            c.far as f32,
            c.texel as f32,
            c.depth_span as f32,
        ];
    }
    u.counts = [count as u32, first, size, 0];
    Ok(u)
}

/// The cascades block of a scene's camera on a screen of `screen` pixels for its first light,
/// `None` when that light is not directional.
pub fn cascades_uniform_of(
    scene: &Scene,
    screen: [u32; 2],
    settings: &CascadeSettings,
) -> Result<Option<CascadesUniform>, String> {
    let LightKind::Directional { direction, .. } = scene.light_at(0).kind else {
        return Ok(None);
    };
    if screen[0] == 0 || screen[1] == 0 {
        return Err(format!("screen {}x{} is empty", screen[0], screen[1]));
    }
    let aspect = f64::from(screen[0]) / f64::from(screen[1]);
    let list = cascades(&scene.camera, aspect, direction, settings)?;
    cascades_uniform(&list, settings.first, settings.size).map(Some)
}

#[cfg(test)]
#[path = "cascades_tests.rs"]
mod tests;
