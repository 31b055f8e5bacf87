//! The scene file as written (`graphs/scenes/*.ron`): a serde mirror, checked by `validate`.
//!
//! Vectors are RON tuples `(x, y, z)`; angles are in degrees; lengths in metres. Every number
//! keeps to a range the GPU holds ([`crate::limits`]): coordinates and lengths within 1e15 m
//! (positive lengths from 1e-15 m), angles from 0.001 degrees, coefficients up to 1e7 per m;
//! directions may have any non-zero finite length. A whole scene must also keep its brightest
//! radiance within 16-bit floats and its depth ranges within f32 (`validate`).

pub use crate::file_atmosphere::{AtmosphereDesc, PlanetDesc};
use serde::Deserialize;

/// One scene file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// The viewer; may be left out when `gltf` brings a camera (this one wins when both do).
    #[serde(default)]
    pub camera: Option<CameraDesc>,
    /// The light, when the scene has one; may be left out when `lights` or `gltf` gives the
    /// lights (this one wins over the glTF file's).
    #[serde(default)]
    pub light: Option<LightDesc>,
    /// The lights, first first, at most [`crate::limits::MAX_LIGHTS`]; an alternative to
    /// `light` (giving both is an error), winning over the glTF file's lights when not empty.
    #[serde(default)]
    pub lights: Vec<LightDesc>,
    /// The homogeneous participating medium; left out where `atmosphere` is the medium.
    #[serde(default)]
    pub medium: Option<MediumDesc>,
    /// A planet's atmosphere as the medium instead (docs/atmosphere.md): the sky, the sun's
    /// disc and the aerial perspective in place of a homogeneous medium's shafts.
    #[serde(default)]
    pub atmosphere: Option<AtmosphereDesc>,
    /// Every light's shadow map (each light has its own, all of this size).
    pub shadow: ShadowDesc,
    /// Radiance added to every lit or unlit surface (albedo x ambient), so shadows are not black;
    /// albedo x ambient at most 65504.
    #[serde(default)]
    pub ambient: f64,
    /// Ray-cast analytic primitives.
    #[serde(default)]
    pub primitives: Vec<PrimitiveDesc>,
    /// A stained-glass pane that tints the light behind it (coloured shafts).
    #[serde(default)]
    pub glass: Option<GlassDesc>,
    /// A glTF 2.0 file whose meshes join the scene's meshes, and whose camera and lights serve
    /// where the scene gives none.
    #[serde(default)]
    pub gltf: Option<GltfDesc>,
    /// Meshes built from parameters on load (no large file to ship).
    #[serde(default)]
    pub generated: Vec<GeneratedDesc>,
}

/// A reference to a glTF 2.0 file (`.gltf` JSON or `.glb`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GltfDesc {
    /// The file, relative to the scene file.
    pub path: String,
    /// Index into the glTF `cameras`; default: the first camera a node places.
    #[serde(default)]
    pub camera: Option<usize>,
    /// Index into the glTF `KHR_lights_punctual` lights: that light alone; default: every
    /// light a node places, in the order of their first placement.
    #[serde(default)]
    pub light: Option<usize>,
}

/// A procedural mesh generator; every parameter has a default.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub enum GeneratedDesc {
    /// A walled court with arched openings, columns and a hanging lattice
    /// ([`crate::atrium::AtriumParams`] documents each parameter and its default).
    Atrium {
        /// Half width (x) and half depth (z) of the floor inside the walls, in metres.
        #[serde(default)]
        half_size: Option<[f64; 2]>,
        /// Wall height in metres.
        #[serde(default)]
        height: Option<f64>,
        /// Wall thickness in metres.
        #[serde(default)]
        wall_thickness: Option<f64>,
        /// Rows of openings stacked up each wall.
        #[serde(default)]
        rows: Option<u32>,
        /// Arched openings per row on each wall.
        #[serde(default)]
        openings: Option<u32>,
        /// Width of an opening as a fraction of its bay, in (0, 1).
        #[serde(default)]
        opening_width: Option<f64>,
        /// Segments of each semicircular arch (even).
        #[serde(default)]
        arch_segments: Option<u32>,
        /// Columns across (x) and deep (z).
        #[serde(default)]
        columns: Option<[u32; 2]>,
        /// Column radius in metres.
        #[serde(default)]
        column_radius: Option<f64>,
        /// Column height in metres.
        #[serde(default)]
        column_height: Option<f64>,
        /// Segments around a column.
        #[serde(default)]
        column_segments: Option<u32>,
        /// Lattice cells across (x), up (y) and deep (z).
        #[serde(default)]
        lattice_cells: Option<[u32; 3]>,
        /// Height of the lattice's lowest and highest bars, in metres.
        #[serde(default)]
        lattice_heights: Option<[f64; 2]>,
        /// Width of a lattice bar's square section, in metres.
        #[serde(default)]
        bar_width: Option<f64>,
    },
    /// A heightfield of rolling hills and ridged mountains over a square
    /// ([`crate::terrain::TerrainParams`] documents each parameter and its default).
    Terrain {
        /// Half the side of the square (x and z), in metres.
        #[serde(default)]
        half_size: Option<f64>,
        /// Centre of the square; its y is the middle of the height range.
        #[serde(default)]
        center: Option<[f64; 3]>,
        /// Quads a side, in [1, 1024].
        #[serde(default)]
        resolution: Option<u32>,
        /// Seed of the noise.
        #[serde(default)]
        seed: Option<u32>,
        /// Peak amplitude in metres, >= 0: heights lie within `center.y +- height`.
        #[serde(default)]
        height: Option<f64>,
        /// Share of the amplitude given to ridged mountains, in [0, 1].
        #[serde(default)]
        ridges: Option<f64>,
        /// Diffuse albedo, RGB in [0, 1].
        #[serde(default)]
        albedo: Option<[f64; 3]>,
    },
}

/// A perspective camera.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraDesc {
    /// Eye position.
    pub position: [f64; 3],
    /// The point the camera looks at.
    pub target: [f64; 3],
    /// World up hint, any non-zero length; must not be parallel to the view direction.
    #[serde(default = "up_y")]
    pub up: [f64; 3],
    /// Vertical field of view in degrees, in [0.001, 180).
    pub fov_y_degrees: f64,
    /// Near plane distance, > 0; the traced distance is at most 65536 times it (f32 depth).
    pub near: f64,
    /// Far plane distance, > near; also the maximum tracing distance, which stops where the
    /// medium's clearest channel passes 2^-12 of the light (ln 4096 / extinction), though never
    /// nearer than the light.
    pub far: f64,
}

fn up_y() -> [f64; 3] {
    [0.0, 1.0, 0.0]
}

/// A light source. Its intensity or irradiance times colour must keep the brightest
/// radiance it forms (on the surface nearest it, and along rays passing it) within 65504, the
/// largest 16-bit float; a point or spot light must be far enough from every surface for its
/// shadow map to start in front of them (the errors give both figures).
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub enum LightDesc {
    /// Omnidirectional point light; its shadow frustum looks at `target`, outside it counts as lit.
    Point {
        /// Light position.
        position: [f64; 3],
        /// Where the shadow frustum looks.
        target: [f64; 3],
        /// Full vertical and horizontal angle of the square shadow frustum, in [0.001, 180).
        #[serde(default = "default_point_fov")]
        shadow_fov_degrees: f64,
        /// Radiant intensity (W/sr), scaled per channel by `color`.
        intensity: f64,
        /// Linear RGB colour.
        #[serde(default = "white")]
        color: [f64; 3],
        /// Whether the primitives shadow this light (default true); `false` lights every
        /// point of the medium and every surface facing it, with no shadow map.
        #[serde(default = "yes")]
        casts_shadows: bool,
    },
    /// Spot light with a hard circular cone; outside the cone there is no light.
    Spot {
        /// Light position.
        position: [f64; 3],
        /// The cone's axis points at this.
        target: [f64; 3],
        /// Cone half-angle in degrees, in [0.001, 90); the shadow frustum's half-angle equals it.
        cone_half_angle_degrees: f64,
        /// Radiant intensity (W/sr), scaled per channel by `color`.
        intensity: f64,
        /// Linear RGB colour.
        #[serde(default = "white")]
        color: [f64; 3],
        /// Whether the primitives shadow this light (default true); `false` lights every
        /// point of the medium and every surface facing it, with no shadow map.
        #[serde(default = "yes")]
        casts_shadows: bool,
    },
    /// Directional light (sun) with an orthographic shadow box.
    Directional {
        /// Direction the light travels (from the sun towards the scene), any non-zero length.
        direction: [f64; 3],
        /// Irradiance (W/m^2) on a plane facing the light, scaled per channel by `color`.
        irradiance: f64,
        /// Linear RGB colour.
        #[serde(default = "white")]
        color: [f64; 3],
        /// Centre of the shadow box.
        shadow_center: [f64; 3],
        /// Half-width of the shadow box; its depth range is twice this along `direction`.
        shadow_extent: f64,
        /// Whether the primitives shadow this light (default true); `false` lights every
        /// point of the medium and every surface facing it, with no shadow map.
        #[serde(default = "yes")]
        casts_shadows: bool,
    },
}

fn default_point_fov() -> f64 {
    120.0
}

fn yes() -> bool {
    true
}

fn white() -> [f64; 3] {
    [1.0, 1.0, 1.0]
}

/// The medium: Rayleigh plus Mie, homogeneous.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MediumDesc {
    /// Rayleigh scattering coefficient per metre, RGB.
    #[serde(default)]
    pub rayleigh: [f64; 3],
    /// Mie scattering coefficient per metre (grey).
    #[serde(default)]
    pub mie: f64,
    /// Extra Mie extinction (absorption) per metre, added to the extinction only.
    #[serde(default)]
    pub mie_absorption: f64,
    /// Phase function of the Mie part.
    #[serde(default)]
    pub mie_phase: PhaseDesc,
}

/// Phase function choice for the Mie constituent.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Default)]
pub enum PhaseDesc {
    /// 1 / (4 pi).
    #[default]
    Isotropic,
    /// Henyey-Greenstein with asymmetry `g` in [-0.99, 0.99].
    HenyeyGreenstein {
        /// Asymmetry parameter.
        g: f64,
    },
    /// Cornette-Shanks with asymmetry `g` in [-0.99, 0.99].
    CornetteShanks {
        /// Asymmetry parameter.
        g: f64,
    },
}

/// Shadow-map settings.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShadowDesc {
    /// Width and height in texels, in [1, 16384].
    pub size: u32,
}

/// An analytic primitive.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub enum PrimitiveDesc {
    /// Infinite plane `dot(normal, p) = offset` (normal, any non-zero length, is normalised on load).
    Plane {
        /// Plane normal; the front side faces it.
        normal: [f64; 3],
        /// Signed distance of the plane from the origin along the normal.
        offset: f64,
        /// Diffuse albedo in [0, 1].
        albedo: [f64; 3],
    },
    /// Axis-aligned box.
    Box {
        /// Centre.
        center: [f64; 3],
        /// Half extents, each > 0.
        half_size: [f64; 3],
        /// Diffuse albedo in [0, 1].
        albedo: [f64; 3],
    },
    /// Sphere.
    Sphere {
        /// Centre.
        center: [f64; 3],
        /// Radius, > 0.
        radius: f64,
        /// Diffuse albedo in [0, 1].
        albedo: [f64; 3],
    },
    /// Capped cylinder along the world Y axis (a column).
    Cylinder {
        /// Centre.
        center: [f64; 3],
        /// Radius, > 0.
        radius: f64,
        /// Half height, > 0.
        half_height: f64,
        /// Diffuse albedo in [0, 1].
        albedo: [f64; 3],
    },
}

/// A rectangular stained-glass pane divided into tiles of cycling colours.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GlassDesc {
    /// Centre of the pane.
    pub center: [f64; 3],
    /// Pane normal.
    pub normal: [f64; 3],
    /// Half width and half height of the pane.
    pub half_size: [f64; 2],
    /// Tile counts across and down, each in [1, 65536].
    pub tiles: [u32; 2],
    /// Transmittance colours in [0, 1], assigned to tiles in turn.
    pub colors: Vec<[f64; 3]>,
}
