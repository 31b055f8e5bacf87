//! epigraph's GPU side: realises a compiled [`epigraph_graph::plan::Plan`] on a wgpu device
//! and records it.

pub mod binding_check;
pub mod gpu;
pub mod reflect;
pub mod samplers;
pub mod shader;

pub use gpu::{Gpu, GpuError, GpuRequest};
pub use shader::{ShaderError, ShaderLibrary};
