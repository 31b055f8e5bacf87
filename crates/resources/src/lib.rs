#![warn(missing_docs)]
//! epigraph's GPU side: realises a compiled [`epigraph_graph::plan::Plan`] on a wgpu device
//! and records it.
//!
//! ```text
//! Gpu::new(&GpuRequest) -> Executor::new(&gpu, &plan, shader_root)
//!     -> set_uniform / import_texture / import_buffer -> run_frame() -> FrameStats
//!     -> read_f32(name) -> save_png / save_exr;  rebuild(&new_plan) on resize
//! ```

pub mod bind;
pub mod binding_check;
pub mod constants;
pub mod error;
pub mod executor;
pub mod gpu;
pub mod image_io;
pub mod pipelines;
pub mod pool;
pub mod prepare;
pub mod readback;
pub mod record;
pub mod reflect;
pub mod samplers;
pub mod shader;
pub mod timing;
pub mod uniforms;

pub use binding_check::{BindingError, Problem};
pub use error::{ExecError, LoadError, LoadErrors};
pub use executor::Executor;
pub use gpu::{Gpu, GpuError, GpuRequest};
pub use image_io::{save_exr, save_png, ToneMap};
pub use pool::{texture_descriptor, RebuildStats};
pub use readback::Readback;
pub use shader::{ShaderError, ShaderLibrary};
pub use timing::{FrameStats, GpuSpan, PassStats};
