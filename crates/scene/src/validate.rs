//! Checks a parsed [`SceneFile`] and builds the [`Scene`], reporting every problem with the
//! file, line and column of the offending value. Values are checked one by one first (ranges
//! in [`crate::limits`]); a scene whose values all pass then has its derived ranges checked:
//! depth resolution of the camera and of every light's shadow map, and the brightest radiance
//! each light forms.

use crate::atmosphere::SceneAtmosphere;
use crate::atrium::generate;
use crate::camera::Camera;
use crate::checker::Checker;
use crate::file::{
    CameraDesc, GlassDesc, LightDesc, MediumDesc, PhaseDesc, PrimitiveDesc, SceneFile,
};
use crate::glass::{Glass, MAX_GLASS_COLORS};
use crate::gltf_load;
use crate::light::{Light, LightKind};
use crate::light_list::{light_sources, wants_gltf_lights};
use crate::medium::{Medium, Phase};
use crate::mesh::MeshSet;
use crate::peak::{check_ambient, check_peak, PeakInputs};
use crate::primitive::{Primitive, Shape};
use crate::ranges::{check_camera_depth, nearest_surface, shadow_depth_range, tracing_distance};
use crate::scene::Scene;
use epigraph_source::{Errors, PathSeg, SourceMap};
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
    let want = (file.camera.is_none(), wants_gltf_lights(file));
    let imported = file
        .gltf
        .as_ref()
        .and_then(|g| c.field("gltf", |c| gltf_load::import(c, path, g, want.0, want.1)));
    let (mut meshes, gltf_camera, gltf_lights, notes) = match imported {
        Some(i) => (i.meshes, i.camera, i.lights, i.notes),
        None => (MeshSet::default(), None, Vec::new(), Vec::new()),
    };
    c.field("generated", |c| {
        for (i, g) in file.generated.iter().enumerate() {
            if let Some(set) = c.index(i, |c| generate(c, g)) {
                meshes.append(set);
            }
        }
    });
    let camera = match (&file.camera, gltf_camera) {
        (Some(d), _) => Some(c.field("camera", |c| c.camera(d))),
        (None, Some(d)) => Some(c.field("gltf", |c| c.camera(&d))),
        (None, None) => {
            if file.gltf.is_none() {
                c.field("camera", |c| {
                    c.fail("the scene has no camera: give `camera`, or a `gltf` file with one")
                });
            }
            None
        }
    };
    let lights: Vec<LightFields> = light_sources(&mut c, file, gltf_lights, &meshes)
        .into_iter()
        .map(|s| {
            let mut fields = c.within(&s.at, |c| c.light(&s.desc));
            fields.at = s.at;
            fields
        })
        .collect();
    let (medium, atmosphere) = scene_medium(&mut c, file);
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
    let (Some(camera), Some(first)) = (camera, lights.first()) else {
        return Err(Errors(c.errors));
    };
    if glass.is_some() && !first.casts_shadows {
        // The glass colours the light through the shadow map's pass: without one, no colour.
        c.within(&first.at, |c| {
            c.field("casts_shadows", |c| {
                c.fail("a light that casts no shadows cannot shine through stained glass")
            })
        });
    }
    if atmosphere.is_some() {
        sun_of_atmosphere(&mut c, &lights);
    }
    if c.errors.is_empty() {
        let mut scene = Scene {
            camera,
            light: first.light(),
            more_lights: lights[1..].iter().map(LightFields::light).collect(),
            medium,
            atmosphere,
            shadow_size,
            ambient,
            primitives,
            glass,
            meshes,
            notes,
        };
        if let Some(mut a) = scene.atmosphere {
            a.planet.sun_irradiance = scene.light.radiance;
            if let Some(hours) = a.time_of_day {
                a.set_time_of_day(&mut scene.light, hours);
            }
            scene.atmosphere = Some(a);
        }
        if let Some(scene) = derive(&mut c, scene, &lights) {
            return Ok(scene);
        }
    }
    Err(Errors(c.errors))
}

/// The scene's medium: `medium` (homogeneous) or `atmosphere` (a planet's, with clear air
/// as the homogeneous medium), exactly one of them.
fn scene_medium(c: &mut Checker, file: &SceneFile) -> (Medium, Option<SceneAtmosphere>) {
    match (&file.medium, &file.atmosphere) {
        (Some(m), None) => (c.field("medium", |c| c.medium(m)), None),
        (None, Some(a)) => (
            Medium::default(),
            Some(c.field("atmosphere", |c| c.atmosphere(a))),
        ),
        (Some(_), Some(_)) => {
            c.fail_at(
                &["atmosphere"],
                "give `medium` (homogeneous) or `atmosphere` (a planet's), not both",
            );
            (Medium::default(), None)
        }
        (None, None) => {
            c.fail("the scene has no medium: give `medium` (homogeneous) or `atmosphere`");
            (Medium::default(), None)
        }
    }
}

/// An atmosphere's sun is the scene's one light, and directional.
fn sun_of_atmosphere(c: &mut Checker, lights: &[LightFields]) {
    let at = |k: usize| lights.get(k).map(|l| l.at.clone()).unwrap_or_default();
    if lights.len() > 1 {
        c.within(&at(1), |c| {
            c.fail(format!(
                "a scene whose medium is an atmosphere takes the sun alone: {} lights given",
                lights.len()
            ))
        });
    } else if !matches!(
        lights.first().map(|l| l.kind),
        Some(LightKind::Directional { .. })
    ) {
        c.within(&at(0), |c| {
            c.fail("the sun of an atmosphere is a `Directional` light")
        });
    }
}

/// A light as checked field by field, before its shadow range is derived.
struct LightFields {
    kind: LightKind,
    power: f64,
    color: DVec3,
    /// Field of the power: `intensity` or `irradiance`.
    power_field: &'static str,
    casts_shadows: bool,
    /// Where the file gives it (`light`, `lights[2]`, ...).
    at: Vec<PathSeg>,
}

impl LightFields {
    /// The scene's light, its shadow range still to derive.
    fn light(&self) -> Light {
        Light {
            kind: self.kind,
            radiance: self.color * self.power,
            near: 0.0,
            far: 0.0,
            casts_shadows: self.casts_shadows,
        }
    }
}

/// Sets the tracing distance and every light's shadow range, and checks what the whole scene
/// implies, each light's figures at that light; `None` when that fails.
fn derive(c: &mut Checker, mut scene: Scene, lights: &[LightFields]) -> Option<Scene> {
    let file_far = scene.camera.far;
    let kinds: Vec<LightKind> = lights.iter().map(|l| l.kind).collect();
    scene.camera.far = tracing_distance(&scene.camera, &scene.medium, &kinds);
    check_camera_depth(c, &scene.camera, file_far);
    let albedo = scene
        .primitives
        .iter()
        .map(|p| p.albedo)
        .chain(
            scene
                .meshes
                .materials
                .iter()
                .map(|m| m.base_color.map(f64::from).into()),
        )
        .fold(DVec3::ZERO, DVec3::max);
    let ambient_fits = check_ambient(c, albedo, scene.ambient);
    let mut ranges = Vec::with_capacity(lights.len());
    for light in lights {
        let at_light = light.kind.position();
        let occluder =
            at_light.and_then(|p| nearest_surface(&scene.primitives, scene.glass.as_ref(), p));
        let range = c.within(&light.at, |c| {
            shadow_depth_range(c, &light.kind, &scene.camera, occluder)
        });
        ranges.push(range.unwrap_or_default());
        if range.is_none() || !ambient_fits {
            continue;
        }
        let reflector = at_light.and_then(|p| nearest_surface(&scene.primitives, None, p));
        let peak = PeakInputs {
            kind: &light.kind,
            color: light.color,
            medium: &scene.medium,
            far: scene.camera.far,
            albedo,
            nearest: reflector.map_or(f64::INFINITY, |n| n.0),
            ambient: scene.ambient,
        };
        c.within(&light.at, |c| {
            check_peak(c, &peak, light.power, &[light.power_field])
        });
    }
    for (light, (near, far)) in scene.lights_mut().zip(ranges) {
        (light.near, light.far) = (near, far);
    }
    c.errors.is_empty().then_some(scene)
}

impl Checker<'_> {
    fn camera(&mut self, d: &CameraDesc) -> Camera {
        let position = self.field("position", |c| c.point(d.position));
        let target = self.field("target", |c| c.point(d.target));
        let up = self.field("up", |c| c.direction(d.up));
        let fov_y = self.field("fov_y_degrees", |c| c.angle(d.fov_y_degrees, 180.0));
        let near = self.field("near", |c| c.length(d.near));
        let far = self.field("far", |c| c.length(d.far));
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

    fn light(&mut self, d: &LightDesc) -> LightFields {
        let (kind, power, power_field, color, casts_shadows) = match *d {
            LightDesc::Point {
                position,
                target,
                shadow_fov_degrees,
                intensity,
                color,
                casts_shadows,
            } => {
                let (position, target) = self.aim(position, target);
                let shadow_fov =
                    self.field("shadow_fov_degrees", |c| c.angle(shadow_fov_degrees, 180.0));
                let kind = LightKind::Point {
                    position,
                    target,
                    shadow_fov,
                };
                (kind, intensity, "intensity", color, casts_shadows)
            }
            LightDesc::Spot {
                position,
                target,
                cone_half_angle_degrees,
                intensity,
                color,
                casts_shadows,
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
                (kind, intensity, "intensity", color, casts_shadows)
            }
            LightDesc::Directional {
                direction,
                irradiance,
                color,
                shadow_center,
                shadow_extent,
                casts_shadows,
            } => {
                let kind = LightKind::Directional {
                    direction: self.field("direction", |c| c.direction(direction)),
                    shadow_center: self.field("shadow_center", |c| c.point(shadow_center)),
                    shadow_extent: self.field("shadow_extent", |c| c.length(shadow_extent)),
                };
                (kind, irradiance, "irradiance", color, casts_shadows)
            }
        };
        let power = self.field(power_field, |c| c.non_negative(power));
        let color = self.field("color", |c| c.non_negative_rgb(color));
        LightFields {
            kind,
            power,
            color,
            power_field,
            casts_shadows,
            at: Vec::new(),
        }
    }

    fn medium(&mut self, d: &MediumDesc) -> Medium {
        let rayleigh = self.field("rayleigh", |c| c.coefficient_rgb(d.rayleigh));
        let mie = self.field("mie", |c| c.coefficient(d.mie));
        let mie_absorption = self.field("mie_absorption", |c| c.coefficient(d.mie_absorption));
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

    fn primitive(&mut self, d: &PrimitiveDesc) -> Primitive {
        let (shape, albedo) = match *d {
            PrimitiveDesc::Plane {
                normal,
                offset,
                albedo,
            } => {
                let shape = Shape::Plane {
                    normal: self.field("normal", |c| c.direction(normal)),
                    offset: self.field("offset", |c| c.coordinate(offset)),
                };
                (shape, albedo)
            }
            PrimitiveDesc::Box {
                center,
                half_size,
                albedo,
            } => {
                let center = self.field("center", |c| c.point(center));
                self.field("half_size", |c| c.lengths(&half_size));
                let half_size = DVec3::from_array(half_size);
                (Shape::Box { center, half_size }, albedo)
            }
            PrimitiveDesc::Sphere {
                center,
                radius,
                albedo,
            } => {
                let shape = Shape::Sphere {
                    center: self.field("center", |c| c.point(center)),
                    radius: self.field("radius", |c| c.length(radius)),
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
                    radius: self.field("radius", |c| c.length(radius)),
                    half_height: self.field("half_height", |c| c.length(half_height)),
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
        self.field("half_size", |c| c.lengths(&d.half_size));
        self.field("tiles", |c| c.tiles(d.tiles));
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
