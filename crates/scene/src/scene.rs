//! The validated scene: everything a frame needs, in f64, with derived matrices.

use crate::atmosphere::SceneAtmosphere;
use crate::camera::Camera;
use crate::glass::Glass;
use crate::light::Light;
use crate::medium::Medium;
use crate::mesh::MeshSet;
use crate::primitive::Primitive;

/// A checked scene (see [`crate::load`]).
///
/// A scene always has at least one light: [`Scene::light`] is the first, [`Scene::more_lights`]
/// the rest (at most [`crate::limits::MAX_LIGHTS`] in all). Light `k` of [`Scene::lights`] and
/// [`Scene::light_at`] is the file's `lights[k]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The viewer.
    pub camera: Camera,
    /// The first light (the one the stained glass tints).
    pub light: Light,
    /// The lights after the first, in file order (empty for a scene of one light).
    pub more_lights: Vec<Light>,
    /// The homogeneous medium (clear air, all zero, where `atmosphere` is the medium).
    pub medium: Medium,
    /// A planet's atmosphere, the scene's medium instead of `medium`.
    pub atmosphere: Option<SceneAtmosphere>,
    /// Shadow-map width and height in texels.
    pub shadow_size: u32,
    /// Ambient radiance factor applied to albedo everywhere.
    pub ambient: f64,
    /// Ray-cast primitives.
    pub primitives: Vec<Primitive>,
    /// Optional stained glass (coloured shafts).
    pub glass: Option<Glass>,
    /// Meshes the file brings (glTF, generated); empty for scenes of analytic primitives only.
    pub meshes: MeshSet,
    /// What loading left out or chose, one line each (a glTF file's ignored extensions, the
    /// glTF light used), for the user to read.
    pub notes: Vec<String>,
}

impl Scene {
    /// Maximum tracing distance D: the camera's far plane, clamped to the medium's reach.
    pub fn max_distance(&self) -> f64 {
        self.camera.far
    }

    /// Range D of the point-light table G(h, a), h in [0, D], a in [-D, D]: with the light d
    /// from the camera, a ray's closest approach lies within d of the camera (|s_c| <= d, h <=
    /// d) and its end at most far beyond it (s_o = s_c + S <= d + far), so D = far + max(far,
    /// d): twice the tracing distance while the light is within it, more once a move has
    /// carried the light (or the camera) farther apart.
    ///
    /// With several lights, d is the farthest point or spot light's: one table serves them all.
    pub fn table_range(&self) -> f64 {
        let far = self.camera.far;
        let d = self
            .lights()
            .filter_map(|l| l.kind.position())
            .map(|p| (p - self.camera.position).length())
            .fold(0.0, f64::max);
        far + far.max(d)
    }

    /// Every light, the first ([`Scene::light`]) first, then [`Scene::more_lights`].
    pub fn lights(&self) -> impl Iterator<Item = &Light> {
        std::iter::once(&self.light).chain(&self.more_lights)
    }

    /// Every light, mutably, in the order of [`Scene::lights`].
    pub fn lights_mut(&mut self) -> impl Iterator<Item = &mut Light> {
        std::iter::once(&mut self.light).chain(&mut self.more_lights)
    }

    /// How many lights the scene has (at least 1).
    pub fn light_count(&self) -> usize {
        1 + self.more_lights.len()
    }

    /// Light `index` of [`Scene::lights`]: 0 is [`Scene::light`], k is `more_lights[k - 1]`.
    ///
    /// # Panics
    ///
    /// When `index` is not below [`Scene::light_count`], as slice indexing does.
    pub fn light_at(&self, index: usize) -> &Light {
        match index {
            0 => &self.light,
            k => &self.more_lights[k - 1],
        }
    }

    /// What a rasteriser draws: [`Scene::meshes`] followed by the tessellated primitives
    /// ([`Scene::tessellated`]), in one set.
    pub fn raster_meshes(&self) -> MeshSet {
        let mut set = self.meshes.clone();
        set.append(self.tessellated());
        set
    }
}
