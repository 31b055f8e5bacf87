//! Pipelines and their bind group layouts, derived from reflection and built once.

use crate::binding_check::BindingSource;
use crate::reflect::{BindingKind, ReflectedBinding, SampleKind};
use std::num::NonZeroU64;
use std::path::PathBuf;
use wgpu::{BindGroupLayoutEntry, BindingType, TextureFormat};

/// The built-in vertex stage of fullscreen passes: one triangle covering the target at the
/// far plane (z = 1), with `@location(0) uv` in [0, 1] from the top-left corner.
pub const FULLSCREEN_VS: &str = "\
struct FullscreenOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@vertex
fn fullscreen_vs(@builtin(vertex_index) index: u32) -> FullscreenOut {
    let uv = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    var out: FullscreenOut;
    out.position = vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 1.0, 1.0);
    out.uv = uv;
    return out;
}
";

/// How a pipeline draws or dispatches.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Stages {
    /// A compute entry point.
    Compute {
        /// Entry name.
        entry: String,
    },
    /// The built-in triangle and a fragment entry point.
    Fullscreen {
        /// Fragment entry.
        fragment: String,
    },
    /// A vertex and a fragment entry point of the pass's shader.
    Render {
        /// Vertex entry.
        vertex: String,
        /// Fragment entry.
        fragment: String,
    },
}

/// Everything a pipeline depends on; equal keys share one pipeline across rebuilds.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PipelineKey {
    /// Shader path relative to the shader root.
    pub shader: PathBuf,
    /// Its preprocessor defines: name and `f64::to_bits`.
    pub defines: Vec<(String, u64)>,
    /// Globals rewritten in the IR: read-only storage widened to read-write
    /// ([`widened_globals`]) and uniform blocks read as storage ([`uniforms_as_storage`]).
    pub widened: Vec<String>,
    /// Uniform blocks a render pass reads through the opaque index
    /// ([`crate::opaque_uniforms`]), bound as uniform buffers.
    pub opaque: Vec<String>,
    /// Entry points.
    pub stages: Stages,
    /// Layout entries per bind group, in group order.
    pub groups: Vec<Vec<BindGroupLayoutEntry>>,
    /// Colour target formats in attachment order.
    pub colors: Vec<TextureFormat>,
    /// Depth format and whether depth is written.
    pub depth: Option<(TextureFormat, bool)>,
    /// Pipeline-overridable constants of the pass's module: name and `f64::to_bits`.
    pub constants: Vec<(String, u64)>,
    /// Vertex buffers in slot order: each one attribute's format and shader location.
    pub vertex: Vec<(wgpu::VertexFormat, u32)>,
    /// Primitive, depth-bias and blend state.
    pub raster: Raster,
}

/// The fixed-function state of a draw; the default is what Fullscreen and Render passes use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Raster {
    /// Primitive assembly and culling.
    pub primitive: wgpu::PrimitiveState,
    /// Constant depth bias.
    pub depth_bias: i32,
    /// Slope-scaled depth bias as `f32::to_bits`.
    pub slope_bias_bits: u32,
    /// Blend state of every colour target.
    pub blend: Option<wgpu::BlendState>,
}

impl PipelineKey {
    /// The constants as wgpu takes them.
    fn constant_values(&self) -> Vec<(&str, f64)> {
        self.constants
            .iter()
            .map(|(n, bits)| (n.as_str(), f64::from_bits(*bits)))
            .collect()
    }
}

/// A built pipeline.
#[derive(Debug, Clone)]
pub enum Pipeline {
    /// Compute.
    Compute(wgpu::ComputePipeline),
    /// Render (fullscreen or general).
    Render(wgpu::RenderPipeline),
}

/// A pipeline with the bind group layouts its bind groups must use.
#[derive(Debug, Clone)]
pub struct BuiltPipeline {
    /// What it was built from.
    pub key: PipelineKey,
    /// One layout per group index.
    pub layouts: Vec<wgpu::BindGroupLayout>,
    /// The pipeline.
    pub pipeline: Pipeline,
}

/// Read-only storage buffers placed in the arena, used outside the vertex stage.
///
/// wgpu tracks usage per buffer, not per range: one dispatch or render pass that reads one
/// arena range read-only and writes another would mix STORAGE_READ_ONLY with the exclusive
/// STORAGE_READ_WRITE on the arena. Widening such globals to `read_write` in the IR keeps
/// every arena binding of a pass in one usage; the shader's reads are unchanged.
pub fn widened_globals(
    plan: &epigraph_graph::plan::Plan,
    pass: &epigraph_graph::plan::Pass,
    bindings: &mut [ReflectedBinding],
    sources: &[BindingSource],
) -> Vec<String> {
    let mut widened = Vec::new();
    for (b, source) in bindings.iter_mut().zip(sources) {
        let BindingSource::Resource { use_index, .. } = source else {
            continue;
        };
        let resource = &plan.resources[pass.uses[*use_index].resource.0 as usize];
        let in_arena = matches!(
            resource.placement,
            epigraph_graph::plan::Placement::Arena(_)
        );
        if let BindingKind::Storage { read_only, .. } = &mut b.kind {
            if *read_only && in_arena && !b.stages.contains(wgpu::ShaderStages::VERTEX) {
                *read_only = false;
                widened.push(b.name.clone());
            }
        }
    }
    widened
}

/// Uniform blocks bound as read-only storage buffers instead, on devices that specialise
/// shaders on uniform values ([`crate::UniformBinding`]); the names of the
/// globals moved, for [`widen_module`].
///
/// Lavapipe compiles a pipeline again for the values of the uniforms that steer its branches
/// each time the pipeline is bound (Mesa 22; later versions once per distinct set of values)
/// and keeps every copy: hundreds of kilobytes per pass and frame, and an LLVM compile. A
/// storage binding of the same bytes reads the same values (WGSL lays out both address
/// spaces alike) and is never specialised.
pub fn uniforms_as_storage(bindings: &mut [ReflectedBinding]) -> Vec<String> {
    let mut moved = Vec::new();
    for b in bindings {
        if let BindingKind::Uniform { size } = b.kind {
            b.kind = BindingKind::Storage {
                read_only: true,
                size,
            };
            moved.push(b.name.clone());
        }
    }
    moved
}

/// A copy of `module` with the named globals rewritten: read-only storage made read-write
/// ([`widened_globals`]), uniform blocks made read-only storage ([`uniforms_as_storage`]) and,
/// with `copy_uniforms`, those blocks copied once at the entry points
/// ([`crate::entry_copy::copy_at_entry`]); `info` describes `module`.
pub fn widen_module(
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    widened: &[String],
    copy_uniforms: bool,
) -> naga::Module {
    let mut module = module.clone();
    let mut moved = Vec::new();
    for (handle, var) in module.global_variables.iter_mut() {
        if !var.name.as_ref().is_some_and(|n| widened.contains(n)) {
            continue;
        }
        match &mut var.space {
            naga::AddressSpace::Storage { access } => *access |= naga::StorageAccess::STORE,
            naga::AddressSpace::Uniform => {
                var.space = naga::AddressSpace::Storage {
                    access: naga::StorageAccess::LOAD,
                };
                moved.push(handle);
            }
            _ => {}
        }
    }
    if copy_uniforms {
        crate::entry_copy::copy_at_entry(&mut module, info, &moved);
    }
    module
}

/// Layout entries per group derived from the reflected bindings and what each is bound to.
pub fn layout_entries(
    bindings: &[ReflectedBinding],
    sources: &[BindingSource],
) -> Vec<Vec<BindGroupLayoutEntry>> {
    let groups = bindings.iter().map(|b| b.group + 1).max().unwrap_or(0) as usize;
    let mut out = vec![Vec::new(); groups];
    for (b, source) in bindings.iter().zip(sources) {
        let filterable = matches!(
            source,
            BindingSource::Resource {
                access: epigraph_graph::plan::Access::Filtered,
                ..
            }
        );
        let ty = match (&b.kind, source) {
            (_, BindingSource::Sampler(kind)) => BindingType::Sampler(*kind),
            (BindingKind::Uniform { size }, _) => BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: NonZeroU64::new(*size),
            },
            (BindingKind::Storage { read_only, size }, _) => BindingType::Buffer {
                ty: wgpu::BufferBindingType::Storage {
                    read_only: *read_only,
                },
                has_dynamic_offset: false,
                min_binding_size: NonZeroU64::new(*size),
            },
            (
                BindingKind::Texture {
                    sample,
                    view,
                    multisampled,
                },
                _,
            ) => BindingType::Texture {
                sample_type: match sample {
                    SampleKind::Float => wgpu::TextureSampleType::Float { filterable },
                    SampleKind::Depth => wgpu::TextureSampleType::Depth,
                    SampleKind::Uint => wgpu::TextureSampleType::Uint,
                    SampleKind::Sint => wgpu::TextureSampleType::Sint,
                },
                view_dimension: *view,
                multisampled: *multisampled,
            },
            (
                BindingKind::StorageTexture {
                    access,
                    format,
                    view,
                },
                _,
            ) => BindingType::StorageTexture {
                access: *access,
                format: *format,
                view_dimension: *view,
            },
            // Rejected by the binding check before layouts are built.
            (BindingKind::Sampler { .. } | BindingKind::Unsupported(_), _) => continue,
        };
        out[b.group as usize].push(BindGroupLayoutEntry {
            binding: b.binding,
            visibility: b.stages,
            ty,
            count: None,
        });
    }
    out
}

/// Builds a pipeline; wgpu's validation errors come back as the error string.
pub fn build_pipeline(
    device: &wgpu::Device,
    module: &wgpu::ShaderModule,
    fullscreen_vs: &wgpu::ShaderModule,
    key: PipelineKey,
    label: &str,
) -> Result<BuiltPipeline, String> {
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let layouts: Vec<wgpu::BindGroupLayout> = key
        .groups
        .iter()
        .enumerate()
        .map(|(i, entries)| {
            device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some(&format!("{label} group {i}")),
                entries,
            })
        })
        .collect();
    let layout_refs: Vec<Option<&wgpu::BindGroupLayout>> = layouts.iter().map(Some).collect();
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(label),
        bind_group_layouts: &layout_refs,
        immediate_size: 0,
    });
    let constants = key.constant_values();
    let options = wgpu::PipelineCompilationOptions {
        constants: &constants,
        ..Default::default()
    };
    let pipeline = match &key.stages {
        Stages::Compute { entry } => Pipeline::Compute(device.create_compute_pipeline(
            &wgpu::ComputePipelineDescriptor {
                label: Some(label),
                layout: Some(&layout),
                module,
                entry_point: Some(entry),
                compilation_options: options,
                cache: None,
            },
        )),
        // The built-in vertex module declares no overrides: it gets none.
        Stages::Fullscreen { fragment } => Pipeline::Render(render_pipeline(
            device,
            &layout,
            (fullscreen_vs, "fullscreen_vs", Default::default()),
            (module, fragment, options),
            &key,
            label,
        )),
        Stages::Render { vertex, fragment } => Pipeline::Render(render_pipeline(
            device,
            &layout,
            (module, vertex, options.clone()),
            (module, fragment, options),
            &key,
            label,
        )),
    };
    match crate::error_scope::pop(scope) {
        Some(e) => Err(e.to_string()),
        None => Ok(BuiltPipeline {
            key,
            layouts,
            pipeline,
        }),
    }
}

/// A module, an entry point and its compilation options.
type Stage<'a> = (
    &'a wgpu::ShaderModule,
    &'a str,
    wgpu::PipelineCompilationOptions<'a>,
);

fn render_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    vertex: Stage,
    fragment: Stage,
    key: &PipelineKey,
    label: &str,
) -> wgpu::RenderPipeline {
    let targets: Vec<Option<wgpu::ColorTargetState>> = key
        .colors
        .iter()
        .map(|format| {
            Some(wgpu::ColorTargetState {
                format: *format,
                blend: key.raster.blend,
                write_mask: wgpu::ColorWrites::ALL,
            })
        })
        .collect();
    let attributes: Vec<[wgpu::VertexAttribute; 1]> = key
        .vertex
        .iter()
        .map(|&(format, shader_location)| {
            [wgpu::VertexAttribute {
                format,
                offset: 0,
                shader_location,
            }]
        })
        .collect();
    let buffers: Vec<Option<wgpu::VertexBufferLayout>> = key
        .vertex
        .iter()
        .zip(&attributes)
        .map(|(&(format, _), attributes)| {
            Some(wgpu::VertexBufferLayout {
                array_stride: format.size(),
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes,
            })
        })
        .collect();
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: vertex.0,
            entry_point: Some(vertex.1),
            compilation_options: vertex.2,
            buffers: &buffers,
        },
        primitive: key.raster.primitive,
        depth_stencil: key.depth.map(|(format, write)| wgpu::DepthStencilState {
            format,
            depth_write_enabled: Some(write),
            depth_compare: Some(wgpu::CompareFunction::LessEqual),
            stencil: Default::default(),
            bias: wgpu::DepthBiasState {
                constant: key.raster.depth_bias,
                slope_scale: f32::from_bits(key.raster.slope_bias_bits),
                clamp: 0.0,
            },
        }),
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module: fragment.0,
            entry_point: Some(fragment.1),
            compilation_options: fragment.2,
            targets: &targets,
        }),
        multiview_mask: None,
        cache: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use epigraph_graph::plan::Access;
    use wgpu::{SamplerBindingType, ShaderStages, TextureSampleType, TextureViewDimension};

    fn binding(name: &str, group: u32, binding: u32, kind: BindingKind) -> ReflectedBinding {
        ReflectedBinding {
            name: name.into(),
            group,
            binding,
            kind,
            stages: ShaderStages::FRAGMENT,
            declared_at: (PathBuf::from("s.wgsl"), 1),
        }
    }

    #[test]
    fn layouts_follow_reflection_and_access() {
        let texture = BindingKind::Texture {
            sample: SampleKind::Float,
            view: TextureViewDimension::D2,
            multisampled: false,
        };
        let bindings = [
            binding("a", 0, 0, texture.clone()),
            binding("b", 0, 3, texture),
            binding(
                "linear_clamp",
                0,
                1,
                BindingKind::Sampler { comparison: false },
            ),
            binding("u", 2, 0, BindingKind::Uniform { size: 48 }),
        ];
        let resource = |access| BindingSource::Resource {
            use_index: 0,
            access,
        };
        let sources = [
            resource(Access::Filtered),
            resource(Access::Sampled),
            BindingSource::Sampler(SamplerBindingType::Filtering),
            BindingSource::Uniform("u".into()),
        ];
        let groups = layout_entries(&bindings, &sources);
        assert_eq!(groups.len(), 3, "group 1 is empty but present");
        assert!(groups[1].is_empty());
        let sample = |e: &BindGroupLayoutEntry| match e.ty {
            BindingType::Texture { sample_type, .. } => sample_type,
            _ => panic!("not a texture"),
        };
        assert_eq!(
            sample(&groups[0][0]),
            TextureSampleType::Float { filterable: true }
        );
        assert_eq!(
            sample(&groups[0][1]),
            TextureSampleType::Float { filterable: false }
        );
        assert_eq!(groups[0][1].binding, 3);
        assert_eq!(
            groups[0][2].ty,
            BindingType::Sampler(SamplerBindingType::Filtering)
        );
        assert_eq!(
            groups[2][0].ty,
            BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: NonZeroU64::new(48),
            }
        );
        assert_eq!(groups[2][0].visibility, ShaderStages::FRAGMENT);
    }
}
