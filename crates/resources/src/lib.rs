//! epigraph's GPU side: realises a compiled [`epigraph_graph::plan::Plan`] on a wgpu device
//! and records it.

pub mod gpu;
pub mod shader;

pub use gpu::{Gpu, GpuError, GpuRequest};
pub use shader::{ShaderError, ShaderLibrary};
