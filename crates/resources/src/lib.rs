#![warn(missing_docs)]
//! epigraph's GPU side: realises a compiled [`epigraph_graph::plan::Plan`] on a wgpu device
//! and records it.
//!
//! ```text
//! Gpu::new(&GpuRequest) -> Executor::new(&gpu, &plan, shader_root)
//!     -> set_uniform / import_texture / import_buffer       (any time; priced per frame)
//!     -> one of three frame loops:
//!        batch     run_frame() -> FrameStats                 (submits and waits)
//!        pipelined submit_frame() -> FrameId                 (<= FRAMES_IN_FLIGHT on the GPU)
//!        embedded  prepare_frame() -> FrameId                (uniforms, cached passes, binds)
//!                  host encoder: host passes, encode_frame(&mut encoder), host passes
//!                  queue.submit(host's command buffers)
//!     -> poll_stats() -> [(FrameId, FrameStats)]             (never waits; TIMING_RING deep)
//!     -> finish_frames() at the end; read_f32(name) -> save_png / save_exr
//!     -> rebuild(&new_plan) on resize
//! ```
//!
//! An import that changes rebinds only the passes using it, and bindings are kept for the
//! last few resources imported under each name ([`Executor::bind_groups_created`] counts
//! what is built). A frame prepared while all [`TIMING_RING`] timestamp slots still wait
//! for earlier frames is recorded untimed rather than waiting.
//!
//! A host with passes of its own records the frame into its encoder and submits once:
//!
//! ```no_run
//! # use epigraph_resources::{ExecError, Executor, Gpu};
//! # fn frame(ex: &mut Executor, gpu: &Gpu, swapchain: wgpu::Texture) -> Result<(), ExecError> {
//! ex.import_texture("back_buffer", swapchain)?; // this frame's image: rebinds one pass
//! ex.prepare_frame()?; // uniforms, cached passes, bindings, a timestamp slot
//! let mut encoder = gpu.device.create_command_encoder(&Default::default());
//! // ... the host's passes that fill the graph's imports ...
//! ex.encode_frame(&mut encoder)?; // every pass of the plan, timestamps resolved
//! // ... the host's passes that read its exports (UI, the blit to the swapchain) ...
//! gpu.queue.submit([encoder.finish()]);
//! for (id, stats) in ex.poll_stats()? {
//!     // Frames finished since the last poll, a frame or two behind; never waits.
//!     println!("{id}: {:.3} ms on the GPU", stats.gpu_ms().unwrap_or(0.0));
//! }
//! # Ok(())
//! # }
//! ```
//!
//! Everything a user calls is re-exported here; the modules [`gpu`], [`readback`] and
//! [`shader`] are public for their free functions (adapter descriptions, raw readback,
//! loading one shader outside a plan).

mod bind;
mod bind_cache;
mod binding_check;
mod clock;
mod constants;
mod entry_copy;
mod error;
mod error_scope;
mod executor;
mod frames;
mod geometry;
pub mod gpu;
mod image_io;
mod opaque_uniforms;
mod pipelines;
mod pool;
mod prepare;
pub mod readback;
mod record;
mod reflect;
mod samplers;
mod scoped;
pub mod shader;
mod shader_limits;
mod timestamps;
mod timing;
mod uniform_binding;
mod uniforms;
mod vertex_layout;

pub use binding_check::{BindingError, Problem};
pub use error::{ExecError, LoadError, LoadErrors};
pub use error_scope::late_errors;
pub use executor::{Executor, FRAMES_IN_FLIGHT};
pub use frames::{FrameId, STATS_KEPT};
pub use geometry::{DrawRange, Geometry, GeometryError};
pub use gpu::{Gpu, GpuError, GpuRequest};
pub use image_io::{save_exr, save_png, ToneMap};
pub use pool::{texture_descriptor, PoolError, RebuildStats};
pub use readback::Readback;
pub use shader::{load_shader, load_shader_defined, Defines, Shader, ShaderError, ShaderLibrary};
pub use timestamps::TIMING_RING;
pub use timing::{FrameStats, GpuSpan, PassStats};
pub use uniform_binding::{specialises_on_uniforms, UniformBinding, UNIFORM_BINDING_VAR};
pub use uniforms::UniformError;
