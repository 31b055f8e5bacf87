//! Checks a parsed [`SceneFile`] and builds the [`Scene`], reporting every problem with the
//! file, line and column of the offending value.

use crate::camera::Camera;
use crate::file::{
    CameraDesc, GlassDesc, LightDesc, MediumDesc, PhaseDesc, PrimitiveDesc, SceneFile,
};
use crate::glass::{Glass, MAX_GLASS_COLORS};
use crate::light::{Light, LightKind};
use crate::medium::{Medium, Phase};
use crate::primitive::{Primitive, Shape};
use crate::scene::Scene;
use epigraph_source::{Error, Errors, PathDisplay, PathSeg, SourceMap};
use glam::DVec3;
use std::path::Path;

/// Largest accepted shadow-map size (wgpu's default 2D texture limit is 8192; allow 16k devices).
pub const MAX_SHADOW_SIZE: u32 = 16384;

/// Validates `file` (parsed from `path`, whose positions `map` holds).
pub fn validate(path: &Path, map: &SourceMap, file: &SceneFile) -> Result<Scene, Errors> {
    let mut c = Checker {
        file: path,
        map,
        errors: Vec::new(),
        at: Vec::new(),
    };
    let camera = c.field("camera", |c| c.camera(&file.camera));
    let light = c.field("light", |c| c.light(&file.light, &camera));
    let medium = c.field("medium", |c| c.medium(&file.medium));
    let shadow_size = file.shadow.size;
    if shadow_size == 0 || shadow_size > MAX_SHADOW_SIZE {
        c.field("shadow", |c| {
            c.field("size", |c| {
                c.fail(format!(
                    "shadow map size {shadow_size} must be in [1, {MAX_SHADOW_SIZE}]"
                ))
            })
        });
    }
    let ambient = c.field("ambient", |c| c.non_negative(file.ambient));
    let primitives = c.field("primitives", |c| {
        file.primitives
            .iter()
            .enumerate()
            .map(|(i, p)| c.index(i, |c| c.primitive(p)))
            .collect()
    });
    let glass = file
        .glass
        .as_ref()
        .map(|g| c.field("glass", |c| c.glass(g)));
    if !c.errors.is_empty() {
        return Err(Errors(c.errors));
    }
    Ok(Scene {
        camera,
        light,
        medium,
        shadow_size,
        ambient,
        primitives,
        glass,
    })
}

struct Checker<'a> {
    file: &'a Path,
    map: &'a SourceMap,
    errors: Vec<Error>,
    at: Vec<PathSeg>,
}

impl Checker<'_> {
    fn field<T>(&mut self, name: &str, f: impl FnOnce(&mut Self) -> T) -> T {
        self.at.push(PathSeg::field(name));
        let v = f(self);
        self.at.pop();
        v
    }

    fn index<T>(&mut self, i: usize, f: impl FnOnce(&mut Self) -> T) -> T {
        self.at.push(PathSeg::Index(i));
        let v = f(self);
        self.at.pop();
        v
    }

    /// Records an error at the current path (or its nearest written ancestor).
    fn fail(&mut self, message: impl std::fmt::Display) {
        let at = self.map.locate_nearest(&self.at);
        let text = format!("{}: {message}", PathDisplay(&self.at));
        self.errors.push(Error::new(self.file, at, text));
    }

    fn finite(&mut self, v: f64) -> f64 {
        if !v.is_finite() {
            self.fail(format!("{v} is not a finite number"));
        }
        v
    }

    fn positive(&mut self, v: f64) -> f64 {
        if !(v > 0.0 && v.is_finite()) {
            self.fail(format!("expected a finite number > 0, found {v}"));
        }
        v
    }

    fn non_negative(&mut self, v: f64) -> f64 {
        if !(v >= 0.0 && v.is_finite()) {
            self.fail(format!("expected a finite number >= 0, found {v}"));
        }
        v
    }

    fn point(&mut self, v: [f64; 3]) -> DVec3 {
        if v.iter().any(|x| !x.is_finite()) {
            self.fail(format!("{v:?} has a non-finite component"));
        }
        DVec3::from_array(v)
    }

    fn direction(&mut self, v: [f64; 3]) -> DVec3 {
        let d = self.point(v);
        if d.length() < 1e-12 || !d.is_finite() {
            self.fail(format!("{v:?} is not a direction (zero length)"));
            return DVec3::Y;
        }
        d.normalize()
    }

    fn non_negative_rgb(&mut self, v: [f64; 3]) -> DVec3 {
        if v.iter().any(|x| !(*x >= 0.0 && x.is_finite())) {
            self.fail(format!(
                "{v:?}: every component must be a finite number >= 0"
            ));
        }
        DVec3::from_array(v)
    }

    fn albedo(&mut self, v: [f64; 3]) -> DVec3 {
        if v.iter().any(|x| !(0.0..=1.0).contains(x)) {
            self.fail(format!("{v:?}: every component must be in [0, 1]"));
        }
        DVec3::from_array(v)
    }

    fn angle(&mut self, degrees: f64, max: f64) -> f64 {
        if !(degrees > 0.0 && degrees < max) {
            self.fail(format!("angle {degrees} degrees must be in (0, {max})"));
        }
        degrees.to_radians()
    }

    fn camera(&mut self, d: &CameraDesc) -> Camera {
        let position = self.field("position", |c| c.point(d.position));
        let target = self.field("target", |c| c.point(d.target));
        let up = self.field("up", |c| c.direction(d.up));
        let fov_y = self.field("fov_y_degrees", |c| c.angle(d.fov_y_degrees, 180.0));
        let near = self.field("near", |c| c.positive(d.near));
        let far = self.field("far", |c| c.finite(d.far));
        if far.partial_cmp(&near) != Some(std::cmp::Ordering::Greater) {
            self.field("far", |c| {
                c.fail(format!("far {far} must be greater than near {near}"))
            });
        }
        let view = target - position;
        if view.length() < 1e-12 {
            self.field("target", |c| {
                c.fail("the camera's target equals its position")
            });
        } else if view.normalize().cross(up).length() < 1e-6 {
            self.field("target", |c| {
                c.fail("the camera looks along its up vector; choose a target or an up vector so that target - position is not parallel to up")
            });
        }
        Camera {
            position,
            target,
            up,
            fov_y,
            near,
            far,
        }
    }

    fn aim(&mut self, position: [f64; 3], target: [f64; 3]) -> (DVec3, DVec3) {
        let p = self.field("position", |c| c.point(position));
        let t = self.field("target", |c| c.point(target));
        if (t - p).length() < 1e-12 {
            self.field("target", |c| {
                c.fail("the light's target equals its position")
            });
            return (p, p + DVec3::NEG_Y);
        }
        (p, t)
    }

    fn light(&mut self, d: &LightDesc, camera: &Camera) -> Light {
        let (kind, power, color) = match *d {
            LightDesc::Point {
                position,
                target,
                shadow_fov_degrees,
                intensity,
                color,
            } => {
                let (position, target) = self.aim(position, target);
                let shadow_fov =
                    self.field("shadow_fov_degrees", |c| c.angle(shadow_fov_degrees, 180.0));
                let kind = LightKind::Point {
                    position,
                    target,
                    shadow_fov,
                };
                (
                    kind,
                    self.field("intensity", |c| c.non_negative(intensity)),
                    color,
                )
            }
            LightDesc::Spot {
                position,
                target,
                cone_half_angle_degrees,
                intensity,
                color,
            } => {
                let (position, target) = self.aim(position, target);
                let cone_half_angle = self.field("cone_half_angle_degrees", |c| {
                    c.angle(cone_half_angle_degrees, 90.0)
                });
                let kind = LightKind::Spot {
                    position,
                    target,
                    cone_half_angle,
                };
                (
                    kind,
                    self.field("intensity", |c| c.non_negative(intensity)),
                    color,
                )
            }
            LightDesc::Directional {
                direction,
                irradiance,
                color,
                shadow_center,
                shadow_extent,
            } => {
                let kind = LightKind::Directional {
                    direction: self.field("direction", |c| c.direction(direction)),
                    shadow_center: self.field("shadow_center", |c| c.point(shadow_center)),
                    shadow_extent: self.field("shadow_extent", |c| c.positive(shadow_extent)),
                };
                (
                    kind,
                    self.field("irradiance", |c| c.non_negative(irradiance)),
                    color,
                )
            }
        };
        let color = self.field("color", |c| c.non_negative_rgb(color));
        if let Some(p) = kind.position() {
            let d = (p - camera.position).length();
            if d > camera.far {
                self.field("position", |c| {
                    c.fail(format!(
                        "the light is {d} m from the camera, beyond its far plane ({} m); the point-light table covers only distances up to twice the far plane",
                        camera.far
                    ))
                });
            }
        }
        let (near, far) = shadow_depth_range(&kind, camera);
        Light {
            kind,
            radiance: color * power,
            near,
            far,
        }
    }

    fn medium(&mut self, d: &MediumDesc) -> Medium {
        let rayleigh = self.field("rayleigh", |c| c.non_negative_rgb(d.rayleigh));
        let mie = self.field("mie", |c| c.non_negative(d.mie));
        let mie_absorption = self.field("mie_absorption", |c| c.non_negative(d.mie_absorption));
        let mie_phase = self.field("mie_phase", |c| match d.mie_phase {
            PhaseDesc::Isotropic => Phase::Isotropic,
            PhaseDesc::HenyeyGreenstein { g } => {
                Phase::HenyeyGreenstein(c.field("g", |c| c.asymmetry(g)))
            }
            PhaseDesc::CornetteShanks { g } => {
                Phase::CornetteShanks(c.field("g", |c| c.asymmetry(g)))
            }
        });
        Medium {
            rayleigh,
            mie,
            mie_absorption,
            mie_phase,
        }
    }

    fn asymmetry(&mut self, g: f64) -> f64 {
        if !(g > -1.0 && g < 1.0) {
            self.fail(format!("asymmetry g = {g} must be in (-1, 1)"));
        }
        g
    }

    fn primitive(&mut self, d: &PrimitiveDesc) -> Primitive {
        let (shape, albedo) = match *d {
            PrimitiveDesc::Plane {
                normal,
                offset,
                albedo,
            } => {
                let shape = Shape::Plane {
                    normal: self.field("normal", |c| c.direction(normal)),
                    offset: self.field("offset", |c| c.finite(offset)),
                };
                (shape, albedo)
            }
            PrimitiveDesc::Box {
                center,
                half_size,
                albedo,
            } => {
                let center = self.field("center", |c| c.point(center));
                let half_size = self.field("half_size", |c| {
                    if half_size.iter().any(|h| !(*h > 0.0 && h.is_finite())) {
                        c.fail(format!("{half_size:?}: every half extent must be > 0"));
                    }
                    DVec3::from_array(half_size)
                });
                (Shape::Box { center, half_size }, albedo)
            }
            PrimitiveDesc::Sphere {
                center,
                radius,
                albedo,
            } => {
                let shape = Shape::Sphere {
                    center: self.field("center", |c| c.point(center)),
                    radius: self.field("radius", |c| c.positive(radius)),
                };
                (shape, albedo)
            }
            PrimitiveDesc::Cylinder {
                center,
                radius,
                half_height,
                albedo,
            } => {
                let shape = Shape::Cylinder {
                    center: self.field("center", |c| c.point(center)),
                    radius: self.field("radius", |c| c.positive(radius)),
                    half_height: self.field("half_height", |c| c.positive(half_height)),
                };
                (shape, albedo)
            }
        };
        let albedo = self.field("albedo", |c| c.albedo(albedo));
        Primitive { shape, albedo }
    }

    fn glass(&mut self, d: &GlassDesc) -> Glass {
        let center = self.field("center", |c| c.point(d.center));
        let normal = self.field("normal", |c| c.direction(d.normal));
        self.field("half_size", |c| {
            if d.half_size.iter().any(|h| !(*h > 0.0 && h.is_finite())) {
                c.fail(format!("{:?}: both half sizes must be > 0", d.half_size));
            }
        });
        self.field("tiles", |c| {
            if d.tiles.contains(&0) {
                c.fail(format!("{:?}: tile counts must be >= 1", d.tiles));
            }
        });
        let colors = self.field("colors", |c| {
            if d.colors.is_empty() || d.colors.len() > MAX_GLASS_COLORS {
                c.fail(format!(
                    "{} colours given, expected 1 to {MAX_GLASS_COLORS}",
                    d.colors.len()
                ));
            }
            d.colors
                .iter()
                .enumerate()
                .map(|(i, &rgb)| c.index(i, |c| c.albedo(rgb)))
                .collect()
        });
        Glass::new(center, normal, d.half_size, d.tiles, colors)
    }
}

/// Near and far planes of a perspective light's shadow projection: far reaches the farthest
/// point the camera can see; near keeps depth32float precision (far / near = 4096).
fn shadow_depth_range(kind: &LightKind, camera: &Camera) -> (f64, f64) {
    match *kind {
        LightKind::Directional { shadow_extent, .. } => (0.0, 2.0 * shadow_extent),
        LightKind::Point { position, .. } | LightKind::Spot { position, .. } => {
            let far = (position - camera.position).length() + camera.far;
            (far / 4096.0, far)
        }
    }
}
