//! The host side of epigraph: what turns a scene, a host graph (`graphs/frame.ron` by
//! default), a named variant and a profile's parameters into frames. A [`FrameSpec`] names
//! the graph, the shader directory, the [`Variant`] and the parameter overrides;
//! [`FrameDriver::new`] compiles it for a scene, builds the executor and binds the scene's
//! uniforms, primitives and `epipolar` block ([`scene_inputs`], [`plan_params`]);
//! [`FrameDriver::run_frames`] runs and times frames into `FrameStats` ([`timing`] takes their
//! medians, [`stages`] groups passes by stage); the last frame is read back as the final
//! image, the radiance, the inscattering alone or any resource by name, and compared with a
//! reference ([`metrics`]). The render and bench commands run every frame through it; the
//! [`stability`] suite sweeps failure cases through it and [`debug_views`] draws one frame's
//! sample classification. The interactive hosts (the window viewer, the web page) share their
//! [`settings`] and the grouping of their parameter [`controls`].
//!
//! ```text
//! FrameSpec { graph, variant, params } --FrameDriver::new(gpu, scene)--> executor bound to the
//!     scene --run_frames(k)--> FrameStats --final_image / radiance / inscatter / read(name)
//! ```

#![warn(missing_docs)]

pub mod controls;
pub mod debug_views;
pub mod driver;
pub mod error;
pub mod fly;
pub mod history;
mod inscatter;
pub mod metrics;
pub mod plan_params;
mod scene_change;
pub mod scene_inputs;
pub mod scene_meshes;
pub mod settings;
pub mod stability;
pub mod stages;
pub mod timing;
pub mod variant;

#[cfg(not(target_arch = "wasm32"))]
pub use driver::open_gpu;
pub use driver::{FrameDriver, FrameSpec, DEFAULT_GRAPH};
pub use error::{FrameError, PlanParamsError};
pub use metrics::ErrorMetrics;
pub use variant::{Variant, VARIANTS};
