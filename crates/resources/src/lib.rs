#![warn(missing_docs)]
//! epigraph's GPU side: realises a compiled [`epigraph_graph::plan::Plan`] on a wgpu device
//! and records it.
//!
//! ```text
//! Gpu::new(&GpuRequest) -> Executor::new(&gpu, &plan, shader_root)
//!     -> set_uniform / import_texture / import_buffer -> run_frame() -> FrameStats
//!     -> read_f32(name) -> save_png / save_exr;  rebuild(&new_plan) on resize
//! ```
//!
//! Everything a user calls is re-exported here; the modules [`gpu`], [`readback`] and
//! [`shader`] are public for their free functions (adapter descriptions, raw readback,
//! loading one shader outside a plan).

mod bind;
mod binding_check;
mod constants;
mod error;
mod executor;
pub mod gpu;
mod image_io;
mod pipelines;
mod pool;
mod prepare;
pub mod readback;
mod record;
mod reflect;
mod samplers;
pub mod shader;
mod timing;
mod uniforms;

pub use binding_check::{BindingError, Problem};
pub use error::{ExecError, LoadError, LoadErrors};
pub use executor::Executor;
pub use gpu::{Gpu, GpuError, GpuRequest};
pub use image_io::{save_exr, save_png, ToneMap};
pub use pool::{texture_descriptor, PoolError, RebuildStats};
pub use readback::Readback;
pub use shader::{load_shader, Shader, ShaderError, ShaderLibrary};
pub use timing::{FrameStats, GpuSpan, PassStats};
pub use uniforms::UniformError;
