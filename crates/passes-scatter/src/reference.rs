//! The CPU f64 reference of a whole pixel: the view ray traced like the GPU traces it, light
//! visibility from a (read-back) shadow map with the hardware's 2x2 PCF, the spot cone, the
//! frustum rules and the stained glass, and the inscattering by adaptive quadrature.

use crate::point;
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

/// The ray through the centre of `pixel` ending where a read-back camera depth puts its
/// surface (`depth` 1: nothing hit): what a scene of meshes, which has no primitives to cast,
/// is traced with.
pub fn pixel_ray_at_depth(scene: &Scene, pixel: [u32; 2], size: [u32; 2], depth: f64) -> PixelRay {
    let c = &scene.camera;
    let dir = c.ray_direction([f64::from(pixel[0]), f64::from(pixel[1])], size);
    if depth >= 1.0 {
        return PixelRay {
            origin: c.position,
            dir,
            length: c.far,
            hit: false,
        };
    }
    let (w, h) = (f64::from(size[0]), f64::from(size[1]));
    let ndc = DVec3::new(
        (f64::from(pixel[0]) + 0.5) / w * 2.0 - 1.0,
        1.0 - (f64::from(pixel[1]) + 0.5) / h * 2.0,
        depth,
    );
    let surface = c.view_projection(w / h).inverse().project_point3(ndc);
    PixelRay {
        origin: c.position,
        dir,
        length: (surface - c.position).length().min(c.far),
        hit: true,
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
/// cone, and the colour of the glass tile the light's ray through p crosses.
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
    glass_tint(scene, p) * v
}

/// The pane tints the light's whole ray through p, in front of the pane and behind it, as the
/// light-colour texture seen from the light does (a gobo).
fn glass_tint(scene: &Scene, p: DVec3) -> DVec3 {
    let reach = 4.0 * scene.camera.far;
    match (&scene.glass, scene.light.kind) {
        (Some(g), LightKind::Directional { direction, .. }) => {
            g.transmittance(p - direction * reach, p + direction * reach)
        }
        (Some(g), kind) => {
            let from = kind.position().unwrap_or(p);
            g.transmittance(from, from + (p - from).normalize_or_zero() * reach)
        }
        (None, _) => DVec3::ONE,
    }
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
/// rough first estimate. The ray is cut at the frustum and cone boundaries, at the point
/// nearest a point light, and (with a shadow map) at every quarter texel crossed, so each
/// piece holds only a few of the PCF's depth-comparison jumps.
pub fn inscatter(scene: &Scene, shadow: Option<&ShadowMap>, ray: &PixelRay, rel_tol: f64) -> DVec3 {
    let mut ends: Vec<f64> = vec![0.0];
    ends.extend(jumps(scene, ray, 2048));
    if let Some(light) = scene.light.kind.position() {
        ends.push((light - ray.origin).dot(ray.dir).clamp(0.0, ray.length));
    }
    ends.push(ray.length);
    ends.sort_by(f64::total_cmp);
    let mut breaks = ends.clone();
    if let Some(map) = shadow {
        for w in ends.windows(2) {
            let mid = ray.origin + ray.dir * (0.5 * (w[0] + w[1]));
            if w[1] > w[0] && in_frustum(scene, mid) {
                breaks.extend(texel_steps(scene, map.size * 4, ray, w[0], w[1]));
            }
        }
        breaks.retain(|s| (0.0..=ray.length).contains(s));
        breaks.sort_by(f64::total_cmp);
        breaks.dedup();
    }
    let f = |s: f64| visibility(scene, shadow, ray.origin + ray.dir * s) * unlit(scene, ray, s);
    let rough = crate::quadrature::integrate_pieces(f, &breaks, f64::INFINITY);
    crate::quadrature::integrate_pieces(f, &breaks, rel_tol * rough.max_element().max(1e-30))
}

/// The unshadowed integrand at distance s along the ray (point, spot or sun).
fn unlit(scene: &Scene, ray: &PixelRay, s: f64) -> DVec3 {
    let medium = &scene.medium;
    let radiance = scene.light.radiance;
    match scene.light.kind {
        LightKind::Directional { direction, .. } => {
            radiance
                * crate::phase::p_sigma(medium, ray.dir.dot(-direction))
                * (-medium.extinction() * s).exp()
        }
        kind => point::integrand(
            medium,
            radiance,
            kind.position().unwrap_or(DVec3::ZERO),
            ray.origin,
            ray.dir,
            s,
        ),
    }
}

/// Visibility samples per step when bounding its variation.
const BOUND_SAMPLES: usize = 9;

/// Bound on how far a march that takes one visibility sample per shadow-map texel step (at
/// the step's middle, as the brute force does) can differ from the continuous PCF integral:
/// the sum over the steps inside the light frustum of (largest - smallest visibility sampled
/// in the step) x (unshadowed integral over the step), per channel. Steps are laid out as
/// the GPU lays them out: one per texel crossed, equal in shadow-map space.
pub fn step_visibility_bound(scene: &Scene, shadow: &ShadowMap, ray: &PixelRay) -> DVec3 {
    let inside = |s: f64| {
        let p = ray.origin + ray.dir * s;
        in_frustum(scene, p) && in_cone(scene, p)
    };
    let mut ends: Vec<f64> = vec![0.0];
    ends.extend(jumps(scene, ray, 2048));
    ends.push(ray.length);
    let spans: Vec<(f64, f64)> = ends
        .windows(2)
        .filter(|w| w[1] > w[0] && inside(0.5 * (w[0] + w[1])))
        .map(|w| (w[0], w[1]))
        .collect();
    let (Some(&(lo, _)), Some(&(_, hi))) = (spans.first(), spans.last()) else {
        return DVec3::ZERO;
    };
    let steps = texel_steps(scene, shadow.size, ray, lo, hi);
    let mut bound = DVec3::ZERO;
    for w in steps.windows(2) {
        let (s0, s1) = (w[0], w[1]);
        let mut vmin = DVec3::splat(f64::INFINITY);
        let mut vmax = DVec3::splat(f64::NEG_INFINITY);
        for m in 0..BOUND_SAMPLES {
            let s = s0 + (s1 - s0) * m as f64 / (BOUND_SAMPLES - 1) as f64;
            let v = visibility(scene, Some(shadow), ray.origin + ray.dir * s);
            vmin = vmin.min(v);
            vmax = vmax.max(v);
        }
        let spread = vmax - vmin;
        if spread.max_element() > 0.0 {
            // One 15-point Kronrod panel: the integrand is smooth over one texel step.
            let weight =
                crate::quadrature::integrate(|s| unlit(scene, ray, s), s0, s1, f64::INFINITY);
            bound += spread * weight;
        }
    }
    bound
}

/// Ends of the brute force's steps over [lo, hi]: one per shadow-map texel crossed, equal in
/// shadow-map space, so distances follow perspective-correct interpolation (s / w and 1 / w
/// are linear there).
pub fn texel_steps(scene: &Scene, size: u32, ray: &PixelRay, lo: f64, hi: f64) -> Vec<f64> {
    let clip = |s: f64| scene.light.view_projection() * (ray.origin + ray.dir * s).extend(1.0);
    let (c_lo, c_hi) = (clip(lo), clip(hi));
    let ndc = |c: glam::DVec4| DVec2::new(c.x / c.w, c.y / c.w);
    let texels = ((ndc(c_hi) - ndc(c_lo)) * 0.5 * f64::from(size)).length();
    let n = (texels.ceil() as usize).clamp(1, 16384);
    (0..=n)
        .map(|k| {
            let t = k as f64 / n as f64;
            let inv_w = (1.0 - t) / c_lo.w + t / c_hi.w;
            ((1.0 - t) * lo / c_lo.w + t * hi / c_hi.w) / inv_w
        })
        .collect()
}

/// The brute force's algorithm in f64 with exact integrals: visibility sampled once per
/// texel step at the step's middle (in shadow-map space) inside the frustum, exact outside.
/// Tells a difference of the algorithm from one of its GPU arithmetic.
pub fn midpoint_march(scene: &Scene, shadow: &ShadowMap, ray: &PixelRay) -> DVec3 {
    let mut ends: Vec<f64> = vec![0.0];
    ends.extend(jumps(scene, ray, 2048));
    ends.push(ray.length);
    let inside = |s: f64| {
        let p = ray.origin + ray.dir * s;
        in_frustum(scene, p) && in_cone(scene, p)
    };
    let mut total = DVec3::ZERO;
    let exact = |a: f64, b: f64| {
        crate::quadrature::integrate(
            |s| visibility(scene, None, ray.origin + ray.dir * s) * unlit(scene, ray, s),
            a,
            b,
            1e-14,
        )
    };
    for w in ends.windows(2) {
        let (a, b) = (w[0], w[1]);
        if b <= a {
            continue;
        }
        if !inside(0.5 * (a + b)) {
            total += exact(a, b);
            continue;
        }
        let steps = texel_steps(scene, shadow.size, ray, a, b);
        let clip = |s: f64| scene.light.view_projection() * (ray.origin + ray.dir * s).extend(1.0);
        let (wa, wb) = (clip(a).w, clip(b).w);
        let n = steps.len() - 1;
        for k in 0..n {
            let t = (k as f64 + 0.5) / n as f64;
            let mid = ((1.0 - t) * a / wa + t * b / wb) / ((1.0 - t) / wa + t / wb);
            let v = visibility(scene, Some(shadow), ray.origin + ray.dir * mid);
            total += v * crate::quadrature::integrate(
                |s| unlit(scene, ray, s),
                steps[k],
                steps[k + 1],
                1e-14,
            );
        }
    }
    total
}

/// Radiance the camera pass shades a surface hit with: albedo / pi times the light's
/// irradiance (inverse square and extinction from a point or spot light), the cosine, the
/// visibility at the point pushed 1.5 shadow-map texels along the normal (PCF, frustum rule,
/// glass) and the cone at the point itself, plus albedo times ambient. Also returns that
/// visibility. `None` for the sky.
pub fn surface_radiance(scene: &Scene, shadow: &ShadowMap, ray: &PixelRay) -> Option<(DVec3, f64)> {
    if !ray.hit {
        return None;
    }
    let (index, hit) = cast(&scene.primitives, ray.origin, ray.dir, 0.0)?;
    let p = ray.origin + ray.dir * hit.t;
    let n = if hit.normal.dot(ray.dir) > 0.0 {
        -hit.normal
    } else {
        hit.normal
    };
    let light = &scene.light;
    let size = f64::from(shadow.size);
    let (irradiance, to_light, texel) = match light.kind {
        LightKind::Directional {
            direction,
            shadow_extent,
            ..
        } => (light.radiance, -direction, 2.0 * shadow_extent / size),
        kind => {
            let position = kind.position().unwrap_or(p);
            let r = (position - p).length();
            let tan_half = match kind {
                LightKind::Spot {
                    cone_half_angle, ..
                } => cone_half_angle.tan(),
                LightKind::Point { shadow_fov, .. } => (0.5 * shadow_fov).tan(),
                LightKind::Directional { .. } => 0.0,
            };
            let dist = (-(light.view().transform_point3(p)).z).max(1e-4);
            let e = light.radiance * (-scene.medium.extinction() * r).exp() / (r * r);
            (e, (position - p) / r, 2.0 * dist * tan_half / size)
        }
    };
    let q = p + n * (1.5 * texel);
    let cone = if in_cone(scene, p) { 1.0 } else { 0.0 };
    let v = visibility_without_cone(scene, shadow, q) * cone;
    let tint = glass_tint(scene, p);
    let albedo = scene.primitives[index].albedo;
    let direct = albedo / std::f64::consts::PI * irradiance * tint * (n.dot(to_light).max(0.0) * v);
    Some((direct + albedo * scene.ambient, v))
}

/// PCF inside the frustum, the frustum rule outside (lit, dark for a spot).
fn visibility_without_cone(scene: &Scene, shadow: &ShadowMap, p: DVec3) -> f64 {
    let spot = matches!(scene.light.kind, LightKind::Spot { .. });
    match scene.light.shadow_coords(p) {
        Some(s) if (0.0..=1.0).contains(&s.x) && (0.0..=1.0).contains(&s.y) && s.z <= 1.0 => {
            shadow.pcf(DVec2::new(s.x, s.y), s.z)
        }
        _ if spot => 0.0,
        _ => 1.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 2 x 2 map: left column at depth 0.25 (occluders), right column empty (1).
    fn map() -> ShadowMap {
        ShadowMap {
            size: 2,
            depth: vec![0.25, 1.0, 0.25, 1.0],
        }
    }

    #[test]
    fn pcf_blends_the_four_comparisons_bilinearly() {
        let m = map();
        // At texel centres PCF is the plain comparison.
        assert_eq!(m.pcf(DVec2::new(0.25, 0.25), 0.5), 0.0);
        assert_eq!(m.pcf(DVec2::new(0.75, 0.25), 0.5), 1.0);
        // Between the columns, weights follow the distance to the texel centres.
        assert!((m.pcf(DVec2::new(0.375, 0.5), 0.5) - 0.25).abs() < 1e-12);
        assert!((m.pcf(DVec2::new(0.5, 0.5), 0.5) - 0.5).abs() < 1e-12);
        // In front of the occluders everything is lit; exactly at a stored depth counts as lit.
        assert_eq!(m.pcf(DVec2::new(0.4, 0.6), 0.2), 1.0);
        assert_eq!(m.pcf(DVec2::new(0.25, 0.25), 0.25), 1.0);
    }

    #[test]
    fn outside_the_map_counts_as_lit() {
        let m = map();
        // Half a texel beyond the left edge: half border (lit), half occluded column.
        assert!((m.pcf(DVec2::new(0.0, 0.25), 0.5) - 0.5).abs() < 1e-12);
        assert_eq!(m.pcf(DVec2::new(-1.0, 0.5), 0.9), 1.0);
    }
}
