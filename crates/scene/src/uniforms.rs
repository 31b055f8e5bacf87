//! `#[repr(C)]` uniform and storage structs laid out like `shaders/common/scene_types.wgsl`
//! (vec3 data padded into vec4s so both sides agree on 16-byte alignment).

use crate::glass::MAX_GLASS_COLORS;
use crate::light::{Light, LightKind};
use crate::primitive::{Primitive, Shape};
use crate::scene::Scene;
use bytemuck::{Pod, Zeroable};
use glam::{DMat4, DVec3, Mat4, UVec4, Vec4};

/// WGSL `Camera`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct CameraUniform {
    /// World -> view.
    pub view: Mat4,
    /// View -> clip.
    pub proj: Mat4,
    /// World -> clip.
    pub view_proj: Mat4,
    /// Clip -> world.
    pub inv_view_proj: Mat4,
    /// xyz eye position, w = 1.
    pub position: Vec4,
    /// xyz unit view direction, w = 0.
    pub forward: Vec4,
    /// near, far, tan(fov_y / 2), aspect.
    pub clip: Vec4,
    /// width, height, 1 / width, 1 / height of the screen.
    pub screen: Vec4,
}

/// WGSL `Light`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct LightUniform {
    /// World -> light clip (the shadow map's projection).
    pub view_proj: Mat4,
    /// World -> light view.
    pub view: Mat4,
    /// Light clip -> world.
    pub inv_view_proj: Mat4,
    /// xyz position (point, spot; the shadow box's eye for directional), w = 1 positional, 0 directional.
    pub position: Vec4,
    /// xyz unit axis (direction the light points or travels), w = cos(cone half-angle) (spot) or -1.
    pub direction: Vec4,
    /// rgb intensity (or irradiance) times colour, w = shadow-map size in texels.
    pub radiance: Vec4,
    /// near, far of the shadow projection, 1 / shadow size, point-light table range D.
    pub params: Vec4,
    /// x = kind (0 point, 1 spot, 2 directional), y = 1 with stained glass, z, w = 0.
    pub kind: UVec4,
    /// x = tan(half field of view) (perspective) or half extent (orthographic), y, z, w = 0.
    pub frustum: Vec4,
}

/// WGSL `Medium`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct MediumUniform {
    /// rgb Rayleigh scattering, w = 0.
    pub rayleigh: Vec4,
    /// x Mie scattering, y Mie absorption, z phase g, w = 0.
    pub mie: Vec4,
    /// rgb extinction beta_R + beta_M + absorption, w = 0.
    pub extinction: Vec4,
    /// x = Mie phase (0 isotropic, 1 Henyey-Greenstein, 2 Cornette-Shanks), y, z, w = 0.
    pub phase: UVec4,
}

/// WGSL `Primitive`, one element of the `primitives` storage array.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct PrimitiveGpu {
    /// x = shape (0 plane, 1 box, 2 sphere, 3 cylinder), y, z, w = 0.
    pub kind: UVec4,
    /// plane: normal, offset; box: centre, 0; sphere: centre, radius; cylinder: centre, radius.
    pub a: Vec4,
    /// box: half size, 0; cylinder: half height, 0, 0, 0; else 0.
    pub b: Vec4,
    /// rgb albedo, w = 0.
    pub albedo: Vec4,
}

/// WGSL `Surfaces`: counts, ambient light and the stained glass.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct SurfacesUniform {
    /// x = primitive count, y = 1 with glass, z = glass tiles across, w = glass tiles down.
    pub counts: UVec4,
    /// x = ambient factor, y = glass colour count, z, w = 0.
    pub ambient: Vec4,
    /// xyz glass centre, w = 0.
    pub glass_center: Vec4,
    /// xyz unit glass normal, w = 0.
    pub glass_normal: Vec4,
    /// xyz width axis times half width, w = half width.
    pub glass_u: Vec4,
    /// xyz height axis times half height, w = half height.
    pub glass_v: Vec4,
    /// Tile colours, rgb, w = 0.
    pub glass_colors: [Vec4; MAX_GLASS_COLORS],
}

fn mat(m: DMat4) -> Mat4 {
    m.as_mat4()
}

fn v4(v: DVec3, w: f64) -> Vec4 {
    v.extend(w).as_vec4()
}

/// Camera block for a screen of `size` pixels.
pub fn camera_uniform(scene: &Scene, size: [u32; 2]) -> CameraUniform {
    let c = &scene.camera;
    let aspect = f64::from(size[0]) / f64::from(size[1]);
    let vp = c.view_projection(aspect);
    CameraUniform {
        view: mat(c.view()),
        proj: mat(c.projection(aspect)),
        view_proj: mat(vp),
        inv_view_proj: mat(vp.inverse()),
        position: v4(c.position, 1.0),
        forward: v4(c.forward(), 0.0),
        clip: Vec4::new(
            c.near as f32,
            c.far as f32,
            (c.fov_y * 0.5).tan() as f32,
            aspect as f32,
        ),
        screen: Vec4::new(
            size[0] as f32,
            size[1] as f32,
            1.0 / size[0] as f32,
            1.0 / size[1] as f32,
        ),
    }
}

/// Light block of the first light, [`Scene::light`] ([`light_uniform_of`] with `first`).
pub fn light_uniform(scene: &Scene) -> LightUniform {
    light_uniform_of(scene, &scene.light, true)
}

/// Light block of one of the scene's lights. The stained glass tints the first light's shafts
/// alone ([`Scene::light`], whose `casts_shadows` loading checks against the glass), so only
/// `first` sets the glass flag `kind.y`; the shadow-map size and the point-light table's
/// range are the scene's, shared by every light.
pub fn light_uniform_of(scene: &Scene, light: &Light, first: bool) -> LightUniform {
    let l = light;
    let vp = l.view_projection();
    let eye = l.view().inverse().transform_point3(DVec3::ZERO);
    let (w, cos_cone, frustum) = match l.kind {
        LightKind::Spot {
            cone_half_angle, ..
        } => (1.0, cone_half_angle.cos(), cone_half_angle.tan()),
        LightKind::Point { shadow_fov, .. } => (1.0, -1.0, (0.5 * shadow_fov).tan()),
        LightKind::Directional { shadow_extent, .. } => (0.0, -1.0, shadow_extent),
    };
    let size = f64::from(scene.shadow_size);
    LightUniform {
        view_proj: mat(vp),
        view: mat(l.view()),
        inv_view_proj: mat(vp.inverse()),
        position: v4(eye, w),
        direction: v4(l.kind.axis(), cos_cone),
        radiance: v4(l.radiance, size),
        params: Vec4::new(
            l.near as f32,
            l.far as f32,
            (1.0 / size) as f32,
            scene.table_range() as f32,
        ),
        kind: UVec4::new(
            l.kind.code(),
            u32::from(first && scene.glass.is_some()),
            0,
            0,
        ),
        frustum: Vec4::new(frustum as f32, 0.0, 0.0, 0.0),
    }
}

/// Medium block.
pub fn medium_uniform(scene: &Scene) -> MediumUniform {
    let m = &scene.medium;
    MediumUniform {
        rayleigh: v4(m.rayleigh, 0.0),
        mie: Vec4::new(
            m.mie as f32,
            m.mie_absorption as f32,
            m.mie_phase.g() as f32,
            0.0,
        ),
        extinction: v4(m.extinction(), 0.0),
        phase: UVec4::new(m.mie_phase.code(), 0, 0, 0),
    }
}

/// One storage-array element.
pub fn primitive_gpu(p: &Primitive) -> PrimitiveGpu {
    let (a, b) = match p.shape {
        Shape::Plane { normal, offset } => (v4(normal, offset), Vec4::ZERO),
        Shape::Box { center, half_size } => (v4(center, 0.0), v4(half_size, 0.0)),
        Shape::Sphere { center, radius } => (v4(center, radius), Vec4::ZERO),
        Shape::Cylinder {
            center,
            radius,
            half_height,
        } => (
            v4(center, radius),
            Vec4::new(half_height as f32, 0.0, 0.0, 0.0),
        ),
    };
    PrimitiveGpu {
        kind: UVec4::new(p.shape.code(), 0, 0, 0),
        a,
        b,
        albedo: v4(p.albedo, 0.0),
    }
}

/// The `primitives` storage array; never empty (one zeroed element beyond the count stands
/// in) because a storage binding needs a non-zero size.
pub fn primitives_gpu(scene: &Scene) -> Vec<PrimitiveGpu> {
    let mut v: Vec<PrimitiveGpu> = scene.primitives.iter().map(primitive_gpu).collect();
    if v.is_empty() {
        v.push(PrimitiveGpu::zeroed());
    }
    v
}

/// Surfaces block.
pub fn surfaces_uniform(scene: &Scene) -> SurfacesUniform {
    let mut s = SurfacesUniform::zeroed();
    s.counts.x = scene.primitives.len() as u32;
    s.ambient.x = scene.ambient as f32;
    if let Some(g) = &scene.glass {
        s.counts.y = 1;
        s.counts.z = g.tiles[0];
        s.counts.w = g.tiles[1];
        s.ambient.y = g.colors.len() as f32;
        s.glass_center = v4(g.center, 0.0);
        s.glass_normal = v4(g.normal, 0.0);
        s.glass_u = v4(g.tangent * g.half_size[0], g.half_size[0]);
        s.glass_v = v4(g.bitangent * g.half_size[1], g.half_size[1]);
        for (dst, c) in s.glass_colors.iter_mut().zip(&g.colors) {
            *dst = v4(*c, 0.0);
        }
    }
    s
}
