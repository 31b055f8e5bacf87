//! The frame driver: one scene through a host graph (`graphs/frame.ron` by default) under a
//! named variant and a parameter set, with frames run, timed and read back. The render and
//! bench commands run every frame through it.
//!
//! ```text
//! FrameSpec { graph, variant, params } --FrameDriver::new(gpu, scene)--> executor bound to the
//!     scene --run_frames(k)--> FrameStats --final_image / radiance / inscatter / read(name)
//! ```

pub mod driver;
pub mod error;
pub mod inscatter;
pub mod metrics;
pub mod stages;
pub mod timing;
pub mod variant;

pub use driver::{open_gpu, FrameDriver, FrameSpec, DEFAULT_GRAPH};
pub use error::FrameError;
pub use metrics::ErrorMetrics;
pub use variant::{Variant, VARIANTS};
