//! Shared helpers of the GPU tests: one device per test binary, graphs compiled from
//! `tests/graphs`, shaders from `tests/shaders`.
#![allow(dead_code)]

use bytemuck::{Pod, Zeroable};
use epigraph_graph::plan::Plan;
use epigraph_graph::{load_and_compile, ParamSet};
use epigraph_resources::{Executor, Gpu, GpuRequest};
use std::path::PathBuf;
use std::sync::OnceLock;

/// The test device: a hardware adapter or lavapipe; no adapter fails the test loudly.
pub fn gpu() -> &'static Gpu {
    static GPU: OnceLock<Gpu> = OnceLock::new();
    GPU.get_or_init(|| {
        let request = GpuRequest {
            features: wgpu::Features::FLOAT32_FILTERABLE,
            ..Default::default()
        };
        Gpu::new(&request).unwrap_or_else(|e| panic!("GPU tests need an adapter: {e}"))
    })
}

/// A device without optional features, for checks that depend on a feature's absence.
pub fn bare_gpu() -> Gpu {
    Gpu::new(&GpuRequest::default()).unwrap_or_else(|e| panic!("GPU tests need an adapter: {e}"))
}

/// Path of a test graph.
pub fn graph_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/graphs")
        .join(name)
}

/// The test shader root.
pub fn shader_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/shaders")
}

/// Compiles a test graph under parameter overrides.
pub fn plan(name: &str, params: &[(&str, f64)]) -> Plan {
    let set = params
        .iter()
        .fold(ParamSet::default(), |s, (n, v)| s.with(n, *v));
    load_and_compile(&graph_path(name), &set).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// An executor for a compiled plan on the shared device.
pub fn executor(plan: &Plan) -> Executor {
    Executor::new(gpu(), plan, &shader_root()).unwrap_or_else(|e| panic!("{e}"))
}

/// The expected value of the test ramp at a texel.
pub fn ramp(x: u32, y: u32) -> f32 {
    x as f32 + 100.0 * y as f32
}

/// The `shade` uniform block of `tests/shaders/known.wgsl`: out = value * scale + offset.
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
pub struct Shade {
    pub scale: f32,
    pub offset: f32,
    pub pad: [f32; 2],
}

impl Shade {
    /// A block with this scale and offset.
    pub const fn new(scale: f32, offset: f32) -> Shade {
        Shade {
            scale,
            offset,
            pad: [0.0; 2],
        }
    }
}

pub mod frame_loop;
