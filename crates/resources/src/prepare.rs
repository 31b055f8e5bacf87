//! Load-time work for a plan: shaders, reflection, binding checks, uniform sizes and
//! pipelines. Every problem of every pass is collected before anything is reported.

use crate::binding_check::{check_pass, BindingSource};
use crate::constants::check_constants;
use crate::error::LoadError;
use crate::pipelines::{
    build_pipeline, layout_entries, uniforms_as_storage, widen_module, widened_globals,
    BuiltPipeline, PipelineKey, Raster, Stages,
};
use crate::reflect::{reflect, BindingKind, ReflectedBinding};
use crate::shader::{define_bits, Shader, ShaderLibrary};
use crate::shader_limits::{check_dispatch, check_uniform};
use crate::uniform_binding::UniformBinding;
use crate::uniforms::Uniforms;
use crate::vertex_layout::{match_inputs, vertex_inputs};
use epigraph_graph::plan::{Access, Pass, PassKind, Plan, ResourceDesc};
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;

/// What recording needs to know about one pass, beyond the plan.
#[derive(Debug, Clone)]
pub struct PreparedPass {
    /// Bindings its entry points use.
    pub bindings: Vec<ReflectedBinding>,
    /// What each binding is bound to.
    pub sources: Vec<BindingSource>,
    /// Index into the pipeline cache; `None` for copies.
    pub pipeline: Option<usize>,
    /// Reflected workgroup size of a compute entry point.
    pub workgroup_size: [u32; 3],
    /// A `Draw` pass's vertex buffers: the geometry attribute each slot binds.
    pub vertex_slots: Vec<usize>,
}

/// A wgpu module's identity: shader path, defines (by bits), widened globals and the blocks
/// read through the opaque index.
pub(crate) type ModuleKey = (PathBuf, Vec<(String, u64)>, Vec<String>, Vec<String>);

/// A render pass's opaque-index rewrite: shader path, defines, blocks and entry points.
type OpaqueKey = (PathBuf, Vec<(String, u64)>, Vec<String>, Vec<String>);

/// Shader modules and pipelines kept across plans.
#[derive(Debug)]
pub struct Cache {
    /// Parsed shaders.
    pub library: ShaderLibrary,
    /// wgpu modules by shader path, defines and widened globals.
    pub modules: HashMap<ModuleKey, wgpu::ShaderModule>,
    /// The built-in fullscreen vertex stage.
    pub fullscreen_vs: wgpu::ShaderModule,
    /// Every pipeline built so far; a plan reuses equal keys.
    pub pipelines: Vec<BuiltPipeline>,
    /// How uniform blocks are bound ([`UniformBinding::for_adapter`]).
    pub uniform_binding: UniformBinding,
    /// Render passes' modules with their blocks read through the opaque index, `None` where
    /// the rewrite does not apply ([`crate::opaque_uniforms`]).
    opaque_modules: HashMap<OpaqueKey, Option<Arc<naga::Module>>>,
}

impl Cache {
    /// An empty cache reading shaders from `root`, validated against what `adapter` and
    /// `device` offer, binding uniform blocks as `uniform_binding` says.
    pub fn new(
        adapter: &wgpu::Adapter,
        device: &wgpu::Device,
        root: &std::path::Path,
        uniform_binding: UniformBinding,
    ) -> Self {
        let fullscreen_vs = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("fullscreen_vs"),
            source: wgpu::ShaderSource::Wgsl(crate::pipelines::FULLSCREEN_VS.into()),
        });
        Cache {
            library: ShaderLibrary::with_capabilities(
                root,
                wgpu_naga_bridge::features_to_naga_capabilities(
                    device.features(),
                    adapter.get_downlevel_capabilities().flags,
                ),
            ),
            modules: HashMap::new(),
            fullscreen_vs,
            pipelines: Vec::new(),
            uniform_binding,
            opaque_modules: HashMap::new(),
        }
    }
}

/// Prepares every pass of `plan`, returning the passes and the uniform blocks they bind.
pub fn prepare(
    device: &wgpu::Device,
    features: wgpu::Features,
    cache: &mut Cache,
    plan: &Plan,
) -> Result<(Vec<PreparedPass>, Uniforms), Vec<LoadError>> {
    let mut errors = Vec::new();
    let mut uniforms = Uniforms::default();
    let mut passes = Vec::with_capacity(plan.passes.len());
    for pass in &plan.passes {
        match prepare_pass(device, features, cache, plan, pass, &mut uniforms) {
            Ok(p) => passes.push(p),
            Err(mut e) => errors.append(&mut e),
        }
    }
    if errors.is_empty() {
        Ok((passes, uniforms))
    } else {
        Err(errors)
    }
}

fn prepare_pass(
    device: &wgpu::Device,
    features: wgpu::Features,
    cache: &mut Cache,
    plan: &Plan,
    pass: &Pass,
    uniforms: &mut Uniforms,
) -> Result<PreparedPass, Vec<LoadError>> {
    let Some(shader_ref) = &pass.shader else {
        return prepare_copy(plan, pass);
    };
    let unsupported = |message: String| LoadError::Unsupported {
        origin: pass.origin.clone(),
        pass: pass.name.clone(),
        message,
    };
    let stages = match (&pass.kind, &shader_ref.vertex_entry) {
        (PassKind::Compute(_), _) => Stages::Compute {
            entry: shader_ref.entry.clone(),
        },
        (PassKind::Fullscreen, _) => Stages::Fullscreen {
            fragment: shader_ref.entry.clone(),
        },
        (PassKind::Render { .. } | PassKind::Draw(_), Some(vertex)) => Stages::Render {
            vertex: vertex.clone(),
            fragment: shader_ref.entry.clone(),
        },
        (PassKind::Render { .. } | PassKind::Draw(_), None) => {
            return Err(vec![unsupported(
                "a Render or Draw pass needs a vertex entry point".into(),
            )])
        }
        (PassKind::Copy { .. }, _) => {
            return Err(vec![unsupported("a Copy pass takes no shader".into())])
        }
    };
    let shader = cache
        .library
        .load_defined(&shader_ref.path, &shader_ref.defines)
        .map_err(|source| {
            vec![LoadError::Shader {
                origin: pass.origin.clone(),
                pass: pass.name.clone(),
                source,
            }]
        })?;
    let entries: Vec<(naga::ShaderStage, &str)> = match &stages {
        Stages::Compute { entry } => vec![(naga::ShaderStage::Compute, entry)],
        Stages::Fullscreen { fragment } => vec![(naga::ShaderStage::Fragment, fragment)],
        Stages::Render { vertex, fragment } => vec![
            (naga::ShaderStage::Vertex, vertex),
            (naga::ShaderStage::Fragment, fragment),
        ],
    };
    let reflection = reflect(&shader, &entries).map_err(|e| {
        vec![LoadError::Entry {
            origin: pass.origin.clone(),
            pass: pass.name.clone(),
            shader: shader_ref.path.clone(),
            message: e.to_string(),
        }]
    })?;
    let sources = check_pass(plan, pass, &shader_ref.path, &reflection.bindings, features)
        .map_err(|errors| errors.into_iter().map(LoadError::from).collect::<Vec<_>>())?;
    let constant_errors = check_constants(pass, &shader_ref.path, &shader.module);
    if !constant_errors.is_empty() {
        return Err(constant_errors);
    }
    let limits = device.limits();
    let mut limit_errors = check_dispatch(pass, reflection.workgroup_size, &limits);
    limit_errors.extend(reflection.bindings.iter().filter_map(|b| {
        check_uniform(
            pass,
            &shader_ref.path,
            b,
            cache.uniform_binding.as_storage(),
            &limits,
        )
    }));
    if !limit_errors.is_empty() {
        return Err(limit_errors);
    }
    let (vertex_slots, vertex, raster) = draw_inputs(plan, pass, &shader, &stages)?;
    let mut bindings = reflection.bindings;
    let mut widened = widened_globals(plan, pass, &mut bindings, &sources);
    for (b, source) in bindings.iter().zip(&sources) {
        if let (BindingSource::Uniform(name), BindingKind::Uniform { size }) = (source, &b.kind) {
            uniforms
                .declare(name, *size, &pass.name)
                .map_err(|source| {
                    vec![LoadError::Uniform {
                        origin: pass.origin.clone(),
                        pass: pass.name.clone(),
                        source,
                    }]
                })?;
        }
    }
    let opaque = opaque_blocks(cache, &shader, &entries, &bindings, &widened, &limits);
    if cache.uniform_binding.as_storage() && opaque.is_none() {
        widened.extend(uniforms_as_storage(&mut bindings));
    }
    let (opaque, opaque_module) = opaque.unzip();
    let key = PipelineKey {
        shader: shader_ref.path.clone(),
        defines: define_bits(&shader_ref.defines),
        widened,
        opaque: opaque.unwrap_or_default(),
        stages,
        groups: layout_entries(&bindings, &sources),
        colors: color_formats(plan, pass),
        depth: depth_target(plan, pass),
        constants: pass
            .constants
            .iter()
            .map(|c| (c.name.clone(), c.value.to_bits()))
            .collect(),
        vertex,
        raster,
    };
    let pipeline = pipeline_for(device, cache, &shader, key, opaque_module.as_deref(), pass)?;
    Ok(PreparedPass {
        bindings,
        sources,
        pipeline: Some(pipeline),
        workgroup_size: reflection.workgroup_size,
        vertex_slots,
    })
}

/// Draw passes: the attribute each vertex buffer slot binds and the pipeline's vertex layout
/// (format and location per slot); every pass: the fixed-function state.
type DrawInputs = (Vec<usize>, Vec<(wgpu::VertexFormat, u32)>, Raster);

fn draw_inputs(
    plan: &Plan,
    pass: &Pass,
    shader: &Shader,
    stages: &Stages,
) -> Result<DrawInputs, Vec<LoadError>> {
    let (PassKind::Draw(draw), Stages::Render { vertex, .. }) = (&pass.kind, stages) else {
        // A Render pass's blending; every other pass draws with the default state.
        let raster = Raster {
            blend: pass.blend,
            ..Raster::default()
        };
        return Ok((Vec::new(), Vec::new(), raster));
    };
    let layout = &plan.geometry[draw.geometry];
    let inputs = vertex_inputs(&shader.module, vertex);
    let slots = match_inputs(pass, &shader.path, vertex, &inputs, layout)?;
    let formats = slots
        .iter()
        .zip(&inputs)
        .map(|(&a, input)| (layout.attributes[a].format, input.location))
        .collect();
    let raster = Raster {
        primitive: wgpu::PrimitiveState {
            topology: draw.topology,
            // Strips restart at the index format's largest value, as WebGPU requires.
            strip_index_format: match draw.topology {
                wgpu::PrimitiveTopology::TriangleStrip | wgpu::PrimitiveTopology::LineStrip => {
                    layout.index
                }
                _ => None,
            },
            front_face: draw.front_face,
            cull_mode: draw.cull,
            ..Default::default()
        },
        depth_bias: draw.depth_bias,
        slope_bias_bits: draw.slope_bias.to_bits(),
        blend: draw.blend,
    };
    Ok((slots, formats, raster))
}

fn prepare_copy(plan: &Plan, pass: &Pass) -> Result<PreparedPass, Vec<LoadError>> {
    if let PassKind::Copy { from, to, .. } = pass.kind {
        let desc = |id: epigraph_graph::plan::ResourceId| &plan.resources[id.0 as usize].desc;
        let same_kind = matches!(
            (desc(from), desc(to)),
            (ResourceDesc::Texture(_), ResourceDesc::Texture(_))
                | (ResourceDesc::Buffer(_), ResourceDesc::Buffer(_))
        );
        if !same_kind {
            return Err(vec![LoadError::Unsupported {
                origin: pass.origin.clone(),
                pass: pass.name.clone(),
                message: "copies go texture to texture or buffer to buffer".into(),
            }]);
        }
    }
    Ok(PreparedPass {
        bindings: Vec::new(),
        sources: Vec::new(),
        pipeline: None,
        workgroup_size: [1, 1, 1],
        vertex_slots: Vec::new(),
    })
}

fn texture_format(
    plan: &Plan,
    id: epigraph_graph::plan::ResourceId,
) -> Option<wgpu::TextureFormat> {
    match &plan.resources[id.0 as usize].desc {
        ResourceDesc::Texture(t) => Some(t.format),
        ResourceDesc::Buffer(_) => None,
    }
}

fn color_formats(plan: &Plan, pass: &Pass) -> Vec<wgpu::TextureFormat> {
    pass.uses
        .iter()
        .filter(|u| matches!(u.access, Access::Color { .. }))
        .filter_map(|u| texture_format(plan, u.resource))
        .collect()
}

fn depth_target(plan: &Plan, pass: &Pass) -> Option<(wgpu::TextureFormat, bool)> {
    pass.uses.iter().find_map(|u| match u.access {
        Access::Depth { write, .. } => texture_format(plan, u.resource).map(|f| (f, write)),
        _ => None,
    })
}

/// A render pass's uniform blocks and its module reading them through the opaque index, on
/// lavapipe's default binding (`storage-copied`): blocks that fit a uniform binding, of a
/// pass that widens no storage, whose source allows the rewrite.
fn opaque_blocks(
    cache: &mut Cache,
    shader: &Shader,
    entries: &[(naga::ShaderStage, &str)],
    bindings: &[ReflectedBinding],
    widened: &[String],
    limits: &wgpu::Limits,
) -> Option<(Vec<String>, Arc<naga::Module>)> {
    let render = entries.iter().all(|e| e.0 != naga::ShaderStage::Compute);
    if cache.uniform_binding != UniformBinding::StorageCopied || !render || !widened.is_empty() {
        return None;
    }
    let mut names = Vec::new();
    for b in bindings {
        if let BindingKind::Uniform { size } = b.kind {
            if size > limits.max_uniform_buffer_binding_size {
                return None;
            }
            names.push(b.name.clone());
        }
    }
    let key = (
        shader.path.clone(),
        define_bits(&shader.defines),
        names.clone(),
        entries.iter().map(|e| e.1.to_owned()).collect(),
    );
    let capabilities = cache.library.capabilities();
    let module = cache.opaque_modules.entry(key).or_insert_with(|| {
        crate::opaque_uniforms::opaque_uniform_reads(
            &shader.composed.text,
            &shader.module,
            &shader.info,
            entries,
            &names,
            capabilities,
        )
        .map(|(_, module)| Arc::new(module))
    });
    Some((names, module.clone()?))
}

fn pipeline_for(
    device: &wgpu::Device,
    cache: &mut Cache,
    shader: &Arc<Shader>,
    key: PipelineKey,
    opaque_module: Option<&naga::Module>,
    pass: &Pass,
) -> Result<usize, Vec<LoadError>> {
    if let Some(i) = cache.pipelines.iter().position(|p| p.key == key) {
        return Ok(i);
    }
    let wgpu_error = |what, message| {
        vec![LoadError::Wgpu {
            origin: pass.origin.clone(),
            pass: pass.name.clone(),
            what,
            message,
        }]
    };
    let module_key = (
        shader.path.clone(),
        key.defines.clone(),
        key.widened.clone(),
        key.opaque.clone(),
    );
    if !cache.modules.contains_key(&module_key) {
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let source = if let Some(module) = opaque_module {
            wgpu::ShaderSource::Naga(std::borrow::Cow::Owned(module.clone()))
        } else if key.widened.is_empty() {
            wgpu::ShaderSource::Wgsl(shader.composed.text.as_str().into())
        } else {
            wgpu::ShaderSource::Naga(std::borrow::Cow::Owned(widen_module(
                &shader.module,
                &shader.info,
                &key.widened,
                cache.uniform_binding == UniformBinding::StorageCopied,
            )))
        };
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(&shader.path.to_string_lossy()),
            source,
        });
        if let Some(e) = crate::error_scope::pop(scope) {
            return Err(wgpu_error("shader module", e.to_string()));
        }
        cache.modules.insert(module_key.clone(), module);
    }
    let module = &cache.modules[&module_key];
    let built = build_pipeline(device, module, &cache.fullscreen_vs, key, &pass.name)
        .map_err(|m| wgpu_error("pipeline", m))?;
    cache.pipelines.push(built);
    Ok(cache.pipelines.len() - 1)
}
