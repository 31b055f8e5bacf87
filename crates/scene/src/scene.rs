//! The validated scene: everything a frame needs, in f64, with derived matrices.

use crate::camera::Camera;
use crate::glass::Glass;
use crate::light::Light;
use crate::medium::Medium;
use crate::mesh::MeshSet;
use crate::primitive::Primitive;

/// A checked scene (see [`crate::load`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The viewer.
    pub camera: Camera,
    /// The light.
    pub light: Light,
    /// The medium.
    pub medium: Medium,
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
    pub fn table_range(&self) -> f64 {
        let far = self.camera.far;
        let d = self
            .light
            .kind
            .position()
            .map_or(0.0, |p| (p - self.camera.position).length());
        far + far.max(d)
    }

    /// What a rasteriser draws: [`Scene::meshes`] followed by the tessellated primitives
    /// ([`Scene::tessellated`]), in one set.
    pub fn raster_meshes(&self) -> MeshSet {
        let mut set = self.meshes.clone();
        set.append(self.tessellated());
        set
    }
}
