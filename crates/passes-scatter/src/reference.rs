//! The CPU f64 reference of a whole pixel: the view ray traced like the GPU traces it, light
//! visibility from a (read-back) shadow map with the hardware's 2x2 PCF, the spot cone, the
//! frustum rules and the stained glass, and the inscattering by adaptive quadrature.

use crate::{directional, point};
use epigraph_scene::light::LightKind;
use epigraph_scene::primitive::cast;
use epigraph_scene::Scene;
use glam::{DVec2, DVec3};

/// A read-back shadow map: depths row-major, texel (0, 0) at the top left.
#[derive(Debug, Clone, PartialEq)]
pub struct ShadowMap {
    /// Width and height in texels.
    pub size: u32,
    /// Depth per texel.
    pub depth: Vec<f32>,
}

impl ShadowMap {
    /// 2x2 PCF as a LessEqual comparison sampler with linear filtering computes it: the
    /// bilinear blend of (reference <= texel) at the four texels around `uv`; texels outside
    /// the map compare as lit (an opaque-white border).
    pub fn pcf(&self, uv: DVec2, reference: f64) -> f64 {
        let n = f64::from(self.size);
        let t = uv * n - DVec2::splat(0.5);
        let base = t.floor();
        let f = t - base;
        let lit = |x: f64, y: f64| {
            let inside = x >= 0.0 && y >= 0.0 && x < n && y < n;
            if !inside {
                return 1.0;
            }
            let d = f64::from(self.depth[y as usize * self.size as usize + x as usize]);
            if reference <= d {
                1.0
            } else {
                0.0
            }
        };
        let (x0, y0) = (base.x, base.y);
        let top = lit(x0, y0) * (1.0 - f.x) + lit(x0 + 1.0, y0) * f.x;
        let bottom = lit(x0, y0 + 1.0) * (1.0 - f.x) + lit(x0 + 1.0, y0 + 1.0) * f.x;
        top * (1.0 - f.y) + bottom * f.y
    }
}

/// A pixel's view ray: origin, unit direction and traced length (to the nearest surface, at
/// most the far-plane distance).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PixelRay {
    /// The camera position.
    pub origin: DVec3,
    /// Unit direction through the pixel centre.
    pub dir: DVec3,
    /// Traced length.
    pub length: f64,
    /// Whether a surface ends the ray (else it is cut at the far distance).
    pub hit: bool,
}

/// The ray through the centre of `pixel` (top-left origin) on a `size` screen.
pub fn pixel_ray(scene: &Scene, pixel: [u32; 2], size: [u32; 2]) -> PixelRay {
    let c = &scene.camera;
    let dir = c.ray_direction([f64::from(pixel[0]), f64::from(pixel[1])], size);
    let hit = cast(&scene.primitives, c.position, dir, 0.0).map(|(_, h)| h.t);
    // A surface counts when in front of the far plane (its depth below 1).
    let far_t = c.far / dir.dot(c.forward());
    match hit {
        Some(t) if t < far_t => PixelRay {
            origin: c.position,
            dir,
            length: t.min(c.far),
            hit: true,
        },
        _ => PixelRay {
            origin: c.position,
            dir,
            length: c.far,
            hit: false,
        },
    }
}

/// Whether p lies inside the light's clip volume (its shadow frustum or box).
fn in_frustum(scene: &Scene, p: DVec3) -> bool {
    let clip = scene.light.view_projection() * p.extend(1.0);
    clip.w > 0.0
        && clip.x.abs() <= clip.w
        && clip.y.abs() <= clip.w
        && clip.z >= 0.0
        && clip.z <= clip.w
}

/// Whether p lies inside a spot light's cone (true for other lights).
fn in_cone(scene: &Scene, p: DVec3) -> bool {
    match scene.light.kind {
        LightKind::Spot {
            position,
            target,
            cone_half_angle,
        } => {
            let axis = (target - position).normalize();
            (p - position).normalize().dot(axis) >= cone_half_angle.cos()
        }
        _ => true,
    }
}

/// Light reaching a medium point per channel (1 = unobstructed white light): PCF inside the
/// frustum (1 without a shadow map), outside it lit for point and sun and dark for a spot, the
/// cone, and the glass's colour on the way from the light.
pub fn visibility(scene: &Scene, shadow: Option<&ShadowMap>, p: DVec3) -> DVec3 {
    let spot = matches!(scene.light.kind, LightKind::Spot { .. });
    let v = if !in_frustum(scene, p) {
        if spot {
            0.0
        } else {
            1.0
        }
    } else if !in_cone(scene, p) {
        0.0
    } else {
        match (shadow, scene.light.shadow_coords(p)) {
            (Some(map), Some(s)) => map.pcf(DVec2::new(s.x, s.y), s.z),
            _ => 1.0,
        }
    };
    let glass = match (&scene.glass, scene.light.kind) {
        (Some(g), LightKind::Directional { direction, .. }) => {
            g.transmittance(p - direction * 4.0 * scene.camera.far, p)
        }
        (Some(g), kind) => g.transmittance(kind.position().unwrap_or(p), p),
        (None, _) => DVec3::ONE,
    };
    glass * v
}

/// Distances along the ray where visibility may jump (frustum and cone boundaries), found by
/// sampling the two indicators at `samples` points and bisecting each change to 1e-9 m.
fn jumps(scene: &Scene, ray: &PixelRay, samples: usize) -> Vec<f64> {
    let class = |s: f64| {
        let p = ray.origin + ray.dir * s;
        (in_frustum(scene, p), in_cone(scene, p))
    };
    let mut out = Vec::new();
    let step = ray.length / samples as f64;
    let mut prev = class(0.0);
    for k in 1..=samples {
        let s = k as f64 * step;
        let now = class(s);
        if now != prev {
            let (mut lo, mut hi) = (s - step, s);
            while hi - lo > 1e-9 {
                let mid = 0.5 * (lo + hi);
                if class(mid) == prev {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            out.push(0.5 * (lo + hi));
        }
        prev = now;
    }
    out
}

/// Inscattered radiance along `ray` by f64 adaptive quadrature, to about `rel_tol` of a
/// rough first estimate.
pub fn inscatter(scene: &Scene, shadow: Option<&ShadowMap>, ray: &PixelRay, rel_tol: f64) -> DVec3 {
    let breaks = jumps(scene, ray, 2048);
    let medium = &scene.medium;
    let radiance = scene.light.radiance;
    let run = |tol: f64| match scene.light.kind {
        LightKind::Directional { direction, .. } => {
            let v = |s: f64| visibility(scene, shadow, ray.origin + ray.dir * s);
            let cos = ray.dir.dot(-direction);
            directional::inscatter_quadrature(medium, radiance, cos, ray.length, v, &breaks, tol)
        }
        kind => {
            let light = kind.position().unwrap_or(DVec3::ZERO);
            let v = |p: DVec3| visibility(scene, shadow, p);
            point::inscatter_quadrature(
                medium, radiance, light, ray.origin, ray.dir, ray.length, v, &breaks, tol,
            )
        }
    };
    let rough = run(1e-3);
    run(rel_tol * rough.max_element().max(1e-30))
}
