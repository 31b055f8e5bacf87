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
}

impl Scene {
    /// Maximum tracing distance D: the camera's far plane, clamped to the medium's reach.
    pub fn max_distance(&self) -> f64 {
        self.camera.far
    }

    /// Range D of the point-light table G(h, a), h in [0, D], a in [-D, D]: twice the maximum
    /// tracing distance, because the light lies within the far plane of the camera (checked on
    /// load), so |s_c| <= far and the surface coordinate s_o = s_c + S <= 2 far.
    pub fn table_range(&self) -> f64 {
        2.0 * self.camera.far
    }

    /// What a rasteriser draws: [`Scene::meshes`] followed by the tessellated primitives
    /// ([`Scene::tessellated`]), in one set.
    pub fn raster_meshes(&self) -> MeshSet {
        let mut set = self.meshes.clone();
        set.append(self.tessellated());
        set
    }
}
