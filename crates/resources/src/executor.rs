//! The executor: realises a plan on a device, records and runs frames, reads results back.

use crate::bind::{BindContext, BindError};
use crate::bind_cache::BindCache;
use crate::error::{ExecError, LoadErrors};
use crate::frames::Frames;
use crate::geometry::{check, Geometry, GeometryError, Stored};
use crate::gpu::{feature_names, Gpu};
use crate::pool::{Imported, Physical, Pool, PoolError, RebuildStats};
use crate::prepare::{prepare, Cache, PreparedPass};
use crate::readback::{decode_f32, decoder, read_buffer, read_texture, Readback};
use crate::record::RecordContext;
use crate::samplers::Samplers;
use crate::scoped::scoped;
use crate::shader::ShaderLibrary;
use crate::timestamps::TimingRing;
use crate::uniform_binding::UniformBinding;
use crate::uniforms::Uniforms;
use epigraph_graph::plan::{PassKind, Plan};
use std::collections::BTreeMap;
use std::path::Path;

mod frame;
mod run;

pub use frame::FRAMES_IN_FLIGHT;

/// A plan realised on a device: resources, pipelines, bind groups, timing queries.
#[derive(Debug)]
pub struct Executor {
    gpu: Gpu,
    plan: Plan,
    cache: Cache,
    samplers: Samplers,
    pool: Pool,
    uniforms: Uniforms,
    prepared: Vec<PreparedPass>,
    binds: BindCache,
    timestamps: Option<TimingRing>,
    timing: bool,
    frames: Frames,
    last_rebuild: RebuildStats,
    /// Per pass: the uniform bytes a cached pass last ran with (`None`: must run).
    cached_inputs: Vec<Option<Vec<u8>>>,
    /// Per pass: skipped in the frame being recorded.
    skip: Vec<bool>,
    /// Host geometry by name, checked against the plan's layouts.
    geometry: BTreeMap<String, Stored>,
}

impl Executor {
    /// Loads every shader of `plan` from `shader_root`, checks every binding by reflection
    /// (all errors are collected), builds the pipelines and creates the plan's resources.
    pub fn new(gpu: &Gpu, plan: &Plan, shader_root: &Path) -> Result<Executor, ExecError> {
        let binding = UniformBinding::for_adapter(&gpu.info).map_err(ExecError::UniformBinding)?;
        Executor::with_uniform_binding(gpu, plan, shader_root, binding)
    }

    /// [`Executor::new`] with uniform blocks bound as `binding` says, whatever the adapter.
    pub fn with_uniform_binding(
        gpu: &Gpu,
        plan: &Plan,
        shader_root: &Path,
        binding: UniformBinding,
    ) -> Result<Executor, ExecError> {
        let mut executor = Executor {
            gpu: gpu.clone(),
            plan: plan.clone(),
            cache: Cache::new(&gpu.adapter, &gpu.device, shader_root, binding),
            samplers: Samplers::new(&gpu.device),
            pool: Pool::default(),
            uniforms: Uniforms::default(),
            prepared: Vec::new(),
            binds: BindCache::default(),
            timestamps: None,
            timing: true,
            frames: Frames::default(),
            last_rebuild: RebuildStats::default(),
            cached_inputs: Vec::new(),
            skip: Vec::new(),
            geometry: BTreeMap::new(),
        };
        executor.rebuild(plan)?;
        Ok(executor)
    }

    /// Switches to a new plan (a resize or a profile change): pipelines with unchanged inputs,
    /// textures with unchanged descriptors, the arena and uniform values are kept; the rest
    /// is created. Frames in flight are waited for first (their stats stay to be polled); a
    /// frame prepared and not encoded is dropped. On error the previous plan stays in place.
    pub fn rebuild(&mut self, plan: &Plan) -> Result<RebuildStats, ExecError> {
        let missing = plan.features - self.gpu.device.features();
        if !missing.is_empty() {
            return Err(ExecError::MissingFeatures {
                missing: feature_names(missing),
            });
        }
        self.finish_frames_keeping_stats()?;
        let features = self.gpu.device.features();
        let (prepared, mut uniforms) =
            prepare(&self.gpu.device, features, &mut self.cache, plan).map_err(LoadErrors)?;
        let previous_layouts = self.plan.geometry.clone();
        // Allocation works on copies sharing the old objects, so a failure keeps the old plan.
        let mut pool = self.pool.clone();
        let device = &self.gpu.device;
        let ((stats, timestamps), failed) = scoped(device, || {
            uniforms.realise(
                device,
                self.uniforms.clone(),
                self.cache.uniform_binding.as_storage(),
            );
            (pool.realise(device, plan), self.timing_ring(plan))
        });
        if let Some(e) = failed {
            return Err(ExecError::Wgpu {
                during: "creating the plan's textures and buffers".into(),
                message: e.to_string(),
            });
        }
        self.uniforms = uniforms;
        self.pool = pool;
        self.prepared = prepared;
        self.plan = plan.clone();
        self.last_rebuild = stats;
        self.timestamps = timestamps;
        self.binds.reset(plan);
        // Geometry whose layout changed must be registered again.
        self.geometry.retain(|name, _| {
            let layout = plan.geometry.iter().find(|g| g.name == *name);
            layout.is_some_and(|l| previous_layouts.iter().any(|p| p == l))
        });
        // Reallocated history resources hold nothing yet: every cached pass runs again.
        self.cached_inputs = vec![None; plan.passes.len()];
        self.skip = vec![false; plan.passes.len()];
        // Frames the old ring timed were collected above; the new ring starts free.
        self.frames.prepared = None;
        self.frames.collect(None);
        Ok(self.last_rebuild)
    }

    /// Timestamp queries for every pass but copies, where the device has them.
    fn timing_ring(&self, plan: &Plan) -> Option<TimingRing> {
        if !self.gpu.has_timestamps() {
            return None;
        }
        let timed: Vec<bool> = plan
            .passes
            .iter()
            .map(|p| !matches!(p.kind, PassKind::Copy { .. }))
            .collect();
        TimingRing::new(&self.gpu.device, &self.gpu.queue, &timed)
    }

    /// Registers (or replaces) the geometry `name` that `Draw` passes draw, checked against
    /// the graph's declared layout; priced per frame like an import (nothing is rebound).
    pub fn set_geometry(&mut self, name: &str, geometry: Geometry) -> Result<(), ExecError> {
        let Some(layout) = self.plan.geometry.iter().find(|g| g.name == name) else {
            let declared: Vec<&str> = self.plan.geometry.iter().map(|g| g.name.as_str()).collect();
            return Err(GeometryError::Unknown {
                name: name.to_owned(),
                declared: if declared.is_empty() {
                    "none".to_owned()
                } else {
                    declared.join(", ")
                },
            }
            .into());
        };
        let stored = check(layout, &geometry)?;
        self.geometry.insert(name.to_owned(), stored);
        Ok(())
    }

    /// An error naming the first `Draw` pass whose geometry is not registered.
    fn check_geometry_set(&self) -> Result<(), ExecError> {
        for pass in &self.plan.passes {
            if let PassKind::Draw(draw) = &pass.kind {
                let name = &self.plan.geometry[draw.geometry].name;
                if !self.geometry.contains_key(name) {
                    return Err(GeometryError::Missing {
                        name: name.clone(),
                        pass: pass.name.clone(),
                    }
                    .into());
                }
            }
        }
        Ok(())
    }

    /// Reads every shader file again and rebuilds with `plan` (shader hot reload). On error
    /// the previous pipelines stay in use.
    pub fn reload(&mut self, plan: &Plan) -> Result<RebuildStats, ExecError> {
        let fresh = ShaderLibrary::with_capabilities(
            self.cache.library.root(),
            self.cache.library.capabilities(),
        );
        let library = std::mem::replace(&mut self.cache.library, fresh);
        let kept = std::mem::take(&mut self.cache.pipelines);
        let modules = std::mem::take(&mut self.cache.modules);
        match self.rebuild(plan) {
            Ok(stats) => Ok(stats),
            Err(e) => {
                self.cache.pipelines = kept;
                self.cache.modules = modules;
                self.cache.library = library;
                Err(e)
            }
        }
    }

    /// The plan being run.
    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// What the last `new` or `rebuild` created and kept.
    pub fn last_rebuild(&self) -> RebuildStats {
        self.last_rebuild
    }

    /// Bytes of the textures and arena really created for the plan (uniform, query and
    /// readback buffers excluded); equals `plan.memory.allocated_bytes`.
    pub fn allocated_bytes(&self) -> u64 {
        self.pool.allocated_bytes()
    }

    /// Number of physical textures created for the plan.
    pub fn texture_count(&self) -> usize {
        self.pool.texture_count()
    }

    /// Whether frames report per-pass GPU times.
    pub fn has_timestamps(&self) -> bool {
        self.timing && self.timestamps.is_some()
    }

    /// Turns per-pass GPU timing on or off (on by default where the device has
    /// TIMESTAMP_QUERY) from the next prepared frame; off, a frame records no queries
    /// (`run_frame` still waits for the GPU, for its wall-clock time).
    pub fn set_timing(&mut self, enabled: bool) {
        self.timing = enabled;
    }

    /// Bind groups created since the executor was made: each pass's groups once per plan,
    /// then again only for the passes using an import that changed to a resource not among
    /// the last few bound to it.
    pub fn bind_groups_created(&self) -> u64 {
        self.binds.created()
    }

    /// Whether uniform blocks are bound as read-only storage buffers: on lavapipe, which
    /// would otherwise compile every pipeline again for its uniform values each time it is
    /// bound and keep each copy (memory growing by every frame).
    pub fn uniforms_as_storage(&self) -> bool {
        self.cache.uniform_binding.as_storage()
    }

    /// How uniform blocks are bound ([`UniformBinding::for_adapter`]): every timing a host
    /// reports should name it.
    pub fn uniform_binding(&self) -> UniformBinding {
        self.cache.uniform_binding
    }

    /// The plan's passes whose vertex and fragment stages read their uniform blocks as
    /// uniform buffers through the opaque index (lavapipe's `storage-copied`; see
    /// [`UniformBinding::StorageCopied`]), in plan order.
    pub fn opaque_uniform_passes(&self) -> Vec<&str> {
        self.plan
            .passes
            .iter()
            .zip(&self.prepared)
            .filter(|(_, p)| {
                p.pipeline
                    .is_some_and(|i| !self.cache.pipelines[i].key.opaque.is_empty())
            })
            .map(|(pass, _)| pass.name.as_str())
            .collect()
    }

    /// Whether `shadow_compare` clamps to a white border (else to the edge).
    pub fn shadow_border(&self) -> bool {
        self.samplers.shadow_border
    }

    /// Sets uniform block `name` for the next frames; `T` must have the WGSL struct's size.
    pub fn set_uniform<T: bytemuck::Pod>(
        &mut self,
        name: &str,
        value: &T,
    ) -> Result<(), ExecError> {
        self.set_uniform_bytes(name, bytemuck::bytes_of(value))
    }

    /// Sets uniform block `name` from raw bytes (a layout known only at run time); they
    /// must be the WGSL struct's size.
    pub fn set_uniform_bytes(&mut self, name: &str, bytes: &[u8]) -> Result<(), ExecError> {
        Ok(self.uniforms.set(name, bytes)?)
    }

    /// Reflected size of uniform block `name`, `None` if no pass binds it.
    pub fn uniform_size(&self, name: &str) -> Option<u64> {
        self.uniforms.size(name)
    }

    /// Binds a host texture to an import of the graph, from the next prepared frame. Only
    /// the passes using the import are rebound, and only if the texture is not among the
    /// last few bound to it (a swapchain image seen before costs nothing).
    pub fn import_texture(&mut self, name: &str, texture: wgpu::Texture) -> Result<(), ExecError> {
        self.import(name, Imported::Texture(texture))
    }

    /// Binds a host buffer to an import of the graph, priced like [`Self::import_texture`].
    pub fn import_buffer(&mut self, name: &str, buffer: wgpu::Buffer) -> Result<(), ExecError> {
        self.import(name, Imported::Buffer(buffer))
    }

    fn import(&mut self, name: &str, resource: Imported) -> Result<(), ExecError> {
        if self.pool.import(&self.plan, name, resource)? {
            self.binds.import_changed(name);
        }
        Ok(())
    }

    /// The physical texture of a resource (slot texture or import).
    pub fn texture(&self, name: &str) -> Result<&wgpu::Texture, ExecError> {
        match self.physical(name)? {
            Physical::Texture(t) => Ok(t),
            Physical::Buffer { .. } => Err(ExecError::Readback {
                name: name.into(),
                message: "it is a buffer".into(),
            }),
        }
    }

    fn physical(&self, name: &str) -> Result<Physical<'_>, ExecError> {
        let index = self
            .plan
            .resources
            .iter()
            .position(|r| r.name == name)
            .ok_or_else(|| PoolError::Unknown { name: name.into() })?;
        Ok(self.pool.physical(&self.plan, index)?)
    }

    /// Binds the passes whose imports changed (all of them after a rebuild).
    fn ensure_bound(&mut self) -> Result<(), ExecError> {
        let cx = BindContext {
            device: &self.gpu.device,
            plan: &self.plan,
            pool: &self.pool,
            uniforms: &self.uniforms,
            samplers: &self.samplers,
            pipelines: &self.cache.pipelines,
        };
        self.binds.ensure(&cx, &self.prepared).map_err(|e| match e {
            BindError::Pool(p) => ExecError::Pool(p),
            other => ExecError::Wgpu {
                during: "binding".into(),
                message: other.to_string(),
            },
        })
    }

    /// What recording needs, with a timestamp slot or none; call [`Self::ensure_bound`]
    /// first.
    fn record_context(&self, slot: Option<usize>) -> RecordContext<'_> {
        RecordContext {
            plan: &self.plan,
            prepared: &self.prepared,
            bound: &self.binds,
            pipelines: &self.cache.pipelines,
            timestamps: self.timestamps.as_ref().zip(slot),
            skip: &self.skip,
            geometry: &self.geometry,
        }
    }

    /// The uniform bytes pass `i` reads, in its block order.
    fn uniform_inputs(&self, i: usize) -> Vec<u8> {
        let pass = &self.plan.passes[i];
        pass.uniforms
            .iter()
            .flat_map(|u| {
                self.uniforms
                    .data(&u.block)
                    .unwrap_or_default()
                    .iter()
                    .copied()
            })
            .collect()
    }

    /// Decides which cached passes this frame skips: those whose uniforms are unchanged
    /// since they last ran and whose cached inputs are not rebuilt this frame. Call before
    /// recording; the plan's order puts every producer first.
    fn plan_skips(&mut self) {
        for i in 0..self.plan.passes.len() {
            // Only cached passes pay for gathering their uniform bytes.
            self.skip[i] = self.plan.passes[i].cached
                && self.cached_inputs[i]
                    .as_ref()
                    .is_some_and(|last| *last == self.uniform_inputs(i))
                && !self.reads_a_table_rebuilt(i);
        }
    }

    /// Whether an earlier cached pass that runs this frame writes a resource pass `i` reads.
    fn reads_a_table_rebuilt(&self, i: usize) -> bool {
        let passes = &self.plan.passes;
        passes[i]
            .uses
            .iter()
            .filter(|u| u.access.reads())
            .any(|read| {
                (0..i).any(|j| {
                    passes[j].cached
                        && !self.skip[j]
                        && passes[j]
                            .uses
                            .iter()
                            .any(|w| w.access.writes() && w.resource == read.resource)
                })
            })
    }

    /// After a frame ran: remembers the inputs of the cached passes that ran.
    fn note_cached_runs(&mut self) {
        for i in 0..self.plan.passes.len() {
            if self.plan.passes[i].cached && !self.skip[i] {
                self.cached_inputs[i] = Some(self.uniform_inputs(i));
            }
        }
    }

    /// Whether pass `i` was skipped in the last frame (a cached pass with unchanged inputs).
    pub fn skipped(&self, i: usize) -> bool {
        self.skip.get(i).copied().unwrap_or(false)
    }

    /// Reads a resource back as f32 values: mip 0 of every layer of a texture, or a buffer's
    /// bytes as little-endian f32. Aliased transients hold the slot's last resident's data.
    pub fn read_f32(&self, name: &str) -> Result<Readback, ExecError> {
        let fail = |message: String| ExecError::Readback {
            name: name.into(),
            message,
        };
        let (device, queue) = (&self.gpu.device, &self.gpu.queue);
        match self.physical(name)? {
            Physical::Texture(t) => {
                if !t.usage().contains(wgpu::TextureUsages::COPY_SRC) {
                    return Err(fail("the imported texture lacks COPY_SRC usage".into()));
                }
                let format = t.format();
                let (channels, decode) = decoder(format)
                    .ok_or_else(|| fail(format!("format {format:?} is not readable")))?;
                let texel = if format.is_depth_stencil_format() {
                    format.block_copy_size(Some(wgpu::TextureAspect::DepthOnly))
                } else {
                    format.block_copy_size(None)
                }
                .ok_or_else(|| fail(format!("format {format:?} is not readable")))?;
                let bytes = read_texture(device, queue, t, texel).map_err(fail)?;
                let size = t.size();
                Ok(Readback {
                    width: size.width,
                    height: size.height,
                    layers: size.depth_or_array_layers,
                    channels,
                    data: decode(&bytes),
                })
            }
            Physical::Buffer {
                buffer,
                offset,
                size,
            } => {
                if !buffer.usage().contains(wgpu::BufferUsages::COPY_SRC) {
                    return Err(fail("the imported buffer lacks COPY_SRC usage".into()));
                }
                let bytes = read_buffer(device, queue, buffer, offset, size & !3).map_err(fail)?;
                let data = decode_f32(&bytes);
                Ok(Readback {
                    width: data.len() as u32,
                    height: 1,
                    layers: 1,
                    channels: 1,
                    data,
                })
            }
        }
    }

    /// Reads a resource's raw bytes: a buffer's range, or mip 0 of every layer of a colour
    /// texture in tightly packed rows (exact where `read_f32` rounds, as for 32-bit integers).
    pub fn read_bytes(&self, name: &str) -> Result<Vec<u8>, ExecError> {
        let fail = |message: String| ExecError::Readback {
            name: name.into(),
            message,
        };
        match self.physical(name)? {
            Physical::Buffer {
                buffer,
                offset,
                size,
            } => read_buffer(&self.gpu.device, &self.gpu.queue, buffer, offset, size).map_err(fail),
            Physical::Texture(t) => {
                let texel = t.format().block_copy_size(None).ok_or_else(|| {
                    fail(format!(
                        "format {:?} has no raw bytes; use read_f32",
                        t.format()
                    ))
                })?;
                read_texture(&self.gpu.device, &self.gpu.queue, t, texel).map_err(fail)
            }
        }
    }
}
