//! The epipolar kernels of `shaders/epipolar/`: every file validates with naga and binds in
//! every variant of `graphs/epipolar.ron`, each kernel matches its CPU rule on a real adapter
//! (lavapipe without a GPU; no adapter is a failure that says how to get one), and whole
//! frames match closed forms and quadrature. Sizes stay small for lavapipe.

mod closed_form;
mod closed_form_directional;
mod closed_form_spot;
mod fixture;
mod graph_variants;
mod harness;
mod kernels_vs_cpu;
mod shaders_validate;
mod slice_uv_vs_cpu;
