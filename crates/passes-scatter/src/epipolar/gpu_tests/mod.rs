//! Kernels against their CPU rules on a real adapter, at small sizes for lavapipe.

mod fixture;
mod frame_closed_form;
mod graph_variants;
mod harness;
mod kernels_vs_cpu;
mod slice_uv_vs_cpu;
