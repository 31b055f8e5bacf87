//! Shared setup of the benches: the device, a graph on an executor with every uniform block
//! and import bound to a placeholder of the declared shape.
#![allow(dead_code)]

use epigraph_graph::plan::{Placement, Plan, ResourceDesc};
use epigraph_graph::{load_and_compile, ParamSet};
use epigraph_resources::{texture_descriptor, Executor, Gpu, GpuRequest};
use std::path::{Path, PathBuf};

/// The crate's directory.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The bench device: a hardware adapter or lavapipe.
pub fn gpu() -> Gpu {
    Gpu::new(&GpuRequest {
        features: wgpu::Features::FLOAT32_FILTERABLE,
        ..Default::default()
    })
    .unwrap_or_else(|e| panic!("{e}"))
}

/// `graph` compiled with `params` on an executor, every uniform block set and every import
/// bound to a placeholder.
pub fn executor(gpu: &Gpu, graph: &Path, params: &ParamSet, shaders: &Path) -> Executor {
    let plan = load_and_compile(graph, params).unwrap_or_else(|e| panic!("{e}"));
    let mut ex = Executor::new(gpu, &plan, shaders).unwrap_or_else(|e| panic!("{e}"));
    placeholder_uniforms(&plan, &mut ex);
    placeholder_imports(gpu, &plan, &mut ex);
    ex
}

/// Sets every uniform block to ones: no pass of a bench graph divides by them.
fn placeholder_uniforms(plan: &Plan, ex: &mut Executor) {
    let mut names: Vec<&String> = plan
        .passes
        .iter()
        .flat_map(|p| p.uniforms.iter().map(|u| &u.block))
        .collect();
    names.sort();
    names.dedup();
    for name in names {
        let size = ex.uniform_size(name).unwrap_or(0) as usize;
        let ones: Vec<u8> = 1f32.to_le_bytes().into_iter().cycle().take(size).collect();
        ex.set_uniform_bytes(name, &ones)
            .unwrap_or_else(|e| panic!("{e}"));
    }
}

/// Binds a host resource of the declared shape to every live import.
fn placeholder_imports(gpu: &Gpu, plan: &Plan, ex: &mut Executor) {
    for r in plan
        .resources
        .iter()
        .filter(|r| r.placement == Placement::Imported)
    {
        match &r.desc {
            ResourceDesc::Texture(t) => {
                let texture = gpu.device.create_texture(&texture_descriptor(t, &r.name));
                ex.import_texture(&r.name, texture)
                    .expect("placeholder texture");
            }
            ResourceDesc::Buffer(b) => {
                let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some(&r.name),
                    size: b.size,
                    usage: b.usage,
                    mapped_at_creation: false,
                });
                ex.import_buffer(&r.name, buffer)
                    .expect("placeholder buffer");
            }
        }
    }
}
