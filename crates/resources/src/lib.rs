//! epigraph's GPU side: realises a compiled [`epigraph_graph::plan::Plan`] on a wgpu device
//! and records it.

pub mod binding_check;
pub mod error;
pub mod gpu;
pub mod image_io;
pub mod pipelines;
pub mod pool;
pub mod readback;
pub mod reflect;
pub mod samplers;
pub mod shader;
pub mod timing;
pub mod uniforms;

pub use gpu::{Gpu, GpuError, GpuRequest};
pub use shader::{ShaderError, ShaderLibrary};
