//! Scenes for light-shaft rendering: camera, 1 to 16 lights, a homogeneous medium, a few analytic
//! primitives and triangle meshes (a glTF file, generated ones), read from RON
//! (`graphs/scenes/*.ron`), with the matrices, graph parameters, GPU uniform blocks and the
//! meshes to rasterise ([`Scene::raster_meshes`]) a frame needs.
//!
//! Conventions: right-handed world, Y up, metres; cameras and lights look down their view -Z;
//! clip depth in [0, 1] with 0 at the near plane (camera and shadow map alike, cleared to 1);
//! shadow-map UV has its origin at the top left.

pub mod atmosphere;
pub mod atrium;
mod atrium_wall;
pub mod base64;
pub mod camera;
pub mod cascades;
mod checker;
pub mod file;
pub mod file_atmosphere;
pub mod glass;
pub mod gltf_export;
pub mod gltf_extensions;
pub mod gltf_images;
pub mod gltf_lights;
pub mod gltf_load;
mod gltf_quantized;
mod gltf_read;
pub mod gltf_scene;
pub mod light;
mod light_list;
pub mod limits;
pub mod load;
pub mod medium;
pub mod mesh;
pub mod params;
mod peak;
pub mod primitive;
pub mod ranges;
pub mod reach;
pub mod scale;
pub mod scene;
mod sun_path;
pub mod terrain;
mod tessellate;
pub mod texture_layers;
pub mod uniforms;
pub mod validate;

pub use load::{load, parse};
pub use scene::Scene;
pub use tessellate::ROUND_SEGMENTS;
