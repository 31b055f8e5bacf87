//! Bind groups, attachment views, dispatch arguments and copy ranges of every pass, built
//! once per plan and set of imports so that a frame only records.

use crate::binding_check::BindingSource;
use crate::pipelines::BuiltPipeline;
use crate::pool::{Physical, Pool, PoolError};
use crate::prepare::PreparedPass;
use crate::reflect::BindingKind;
use crate::samplers::Samplers;
use crate::uniforms::Uniforms;
use epigraph_graph::plan::{Access, Dispatch, LoadOp, PassKind, Plan, Rect, Subresource};
use std::num::NonZeroU64;

/// How a compute pass dispatches, resolved.
#[derive(Debug, Clone)]
pub enum BoundDispatch {
    /// Workgroup counts.
    Direct([u32; 3]),
    /// Arguments in a buffer at an offset.
    Indirect(wgpu::Buffer, u64),
    /// Arguments in the arena, copied first into a buffer of their own: wgpu tracks usage
    /// per buffer, and INDIRECT cannot share a dispatch with the arena's storage bindings.
    ArenaIndirect {
        /// The arena and the arguments' offset.
        from: (wgpu::Buffer, u64),
        /// The 12-byte argument buffer dispatched from.
        args: wgpu::Buffer,
    },
}

/// Bytes of indirect dispatch arguments (three u32 workgroup counts).
pub const INDIRECT_ARGS_BYTES: u64 = 12;

/// A copy, resolved.
#[derive(Debug, Clone)]
pub enum BoundCopy {
    /// Every mip of a texture into another, or one rectangle of mip 0 to the same place.
    Texture {
        /// Source.
        from: wgpu::Texture,
        /// Destination.
        to: wgpu::Texture,
        /// The rectangle; `None` for every mip whole.
        region: Option<Rect>,
    },
    /// A buffer range into another.
    Buffer {
        /// Source and offset.
        from: (wgpu::Buffer, u64),
        /// Destination and offset.
        to: (wgpu::Buffer, u64),
        /// Bytes.
        size: u64,
    },
}

/// What a pass records with.
#[derive(Debug, Clone)]
pub enum BoundWork {
    /// A compute dispatch.
    Compute(BoundDispatch),
    /// A draw of `vertices` x `instances`.
    Draw {
        /// Vertex count.
        vertices: u32,
        /// Instance count.
        instances: u32,
        /// The attachment rectangle drawn to (viewport and scissor).
        viewport: Option<Rect>,
    },
    /// The draws of a host geometry (looked up when recording, so a new geometry needs no
    /// rebinding).
    Mesh {
        /// Index into the plan's geometry.
        geometry: usize,
        /// Only draws with this tag.
        only: Option<String>,
        /// The attachment rectangle drawn to.
        viewport: Option<Rect>,
    },
    /// A copy.
    Copy(BoundCopy),
}

/// One pass ready to record.
#[derive(Debug, Clone)]
pub struct BoundPass {
    /// Bind groups by group index.
    pub groups: Vec<wgpu::BindGroup>,
    /// Colour attachments with their operations.
    pub colors: Vec<(wgpu::TextureView, wgpu::Operations<wgpu::Color>)>,
    /// Depth attachment with its operations.
    pub depth: Option<(wgpu::TextureView, wgpu::Operations<f32>)>,
    /// What it records.
    pub work: BoundWork,
}

/// Why a pass could not be bound.
#[derive(Debug, thiserror::Error)]
pub enum BindError {
    /// A resource is missing.
    #[error(transparent)]
    Pool(#[from] PoolError),
    /// A buffer offset breaks the device's alignment.
    #[error("pass `{pass}`: `{name}` sits at byte offset {offset}, not a multiple of the device's storage offset alignment {alignment}")]
    Alignment {
        /// Pass.
        pass: String,
        /// Binding.
        name: String,
        /// Offset.
        offset: u64,
        /// Required alignment.
        alignment: u32,
    },
    /// wgpu rejected a bind group.
    #[error("pass `{pass}`: wgpu rejected a bind group: {message}")]
    Wgpu {
        /// Pass.
        pass: String,
        /// wgpu's message.
        message: String,
    },
}

/// Shared inputs of binding.
pub struct BindContext<'a> {
    /// The device.
    pub device: &'a wgpu::Device,
    /// The plan.
    pub plan: &'a Plan,
    /// Physical resources.
    pub pool: &'a Pool,
    /// Uniform buffers.
    pub uniforms: &'a Uniforms,
    /// Built-in samplers.
    pub samplers: &'a Samplers,
    /// The pipeline cache.
    pub pipelines: &'a [BuiltPipeline],
}

enum Resource {
    View(wgpu::TextureView),
    Buffer(wgpu::Buffer, u64, u64),
    Sampler(wgpu::Sampler),
}

/// Builds the bind groups, attachment views and work of pass `index`; the caller holds an
/// error scope for what wgpu reports.
pub(crate) fn bind_pass(
    cx: &BindContext,
    index: usize,
    prepared: &PreparedPass,
) -> Result<BoundPass, BindError> {
    let pass = &cx.plan.passes[index];
    let physical = |id: epigraph_graph::plan::ResourceId| cx.pool.physical(cx.plan, id.0 as usize);
    let mut resources = Vec::with_capacity(prepared.bindings.len());
    for (b, source) in prepared.bindings.iter().zip(&prepared.sources) {
        resources.push(match source {
            BindingSource::Sampler(_) => {
                Resource::Sampler(cx.samplers.get(&b.name).cloned().ok_or_else(|| {
                    PoolError::Unknown {
                        name: b.name.clone(),
                    }
                })?)
            }
            BindingSource::Uniform(name) => {
                let buffer = cx
                    .uniforms
                    .buffer(name)
                    .ok_or_else(|| PoolError::Unknown { name: name.clone() })?;
                Resource::Buffer(buffer.clone(), 0, buffer.size())
            }
            BindingSource::Resource { use_index, .. } => {
                match physical(pass.uses[*use_index].resource)? {
                    Physical::Texture(t) => {
                        Resource::View(binding_view(t, &b.kind, pass.uses[*use_index].view))
                    }
                    Physical::Buffer {
                        buffer,
                        offset,
                        size,
                    } => {
                        let alignment = cx.device.limits().min_storage_buffer_offset_alignment;
                        if offset % u64::from(alignment) != 0 {
                            return Err(BindError::Alignment {
                                pass: pass.name.clone(),
                                name: b.name.clone(),
                                offset,
                                alignment,
                            });
                        }
                        Resource::Buffer(buffer.clone(), offset, size)
                    }
                }
            }
        });
    }
    let mut groups = Vec::new();
    if let Some(p) = prepared.pipeline {
        for (g, layout) in cx.pipelines[p].layouts.iter().enumerate() {
            let entries: Vec<wgpu::BindGroupEntry> = prepared
                .bindings
                .iter()
                .zip(&resources)
                .filter(|(b, _)| b.group as usize == g)
                .map(|(b, r)| wgpu::BindGroupEntry {
                    binding: b.binding,
                    resource: match r {
                        Resource::View(v) => wgpu::BindingResource::TextureView(v),
                        Resource::Sampler(s) => wgpu::BindingResource::Sampler(s),
                        Resource::Buffer(buffer, offset, size) => {
                            wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                                buffer,
                                offset: *offset,
                                size: NonZeroU64::new(*size),
                            })
                        }
                    },
                })
                .collect();
            groups.push(cx.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some(&format!("{} group {g}", pass.name)),
                layout,
                entries: &entries,
            }));
        }
    }
    let mut colors = Vec::new();
    let mut depth = None;
    for u in &pass.uses {
        match u.access {
            Access::Color { load, store } => {
                let Physical::Texture(t) = physical(u.resource)? else {
                    continue;
                };
                let load = match load {
                    LoadOp::Load => wgpu::LoadOp::Load,
                    LoadOp::Clear([r, g, b, a]) => wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                };
                colors.push((
                    attachment_view(t, u.view),
                    wgpu::Operations {
                        load,
                        store: store_op(store),
                    },
                ));
            }
            Access::Depth { load, store, .. } => {
                let Physical::Texture(t) = physical(u.resource)? else {
                    continue;
                };
                let load = match load {
                    LoadOp::Load => wgpu::LoadOp::Load,
                    LoadOp::Clear([d, ..]) => wgpu::LoadOp::Clear(d as f32),
                };
                depth = Some((
                    attachment_view(t, u.view),
                    wgpu::Operations {
                        load,
                        store: store_op(store),
                    },
                ));
            }
            _ => {}
        }
    }
    let work = match pass.kind {
        PassKind::Compute(Dispatch::Groups(g)) => BoundWork::Compute(BoundDispatch::Direct(g)),
        PassKind::Compute(Dispatch::Threads(t)) => {
            let w = prepared.workgroup_size;
            BoundWork::Compute(BoundDispatch::Direct([
                t[0].div_ceil(w[0].max(1)),
                t[1].div_ceil(w[1].max(1)),
                t[2].div_ceil(w[2].max(1)),
            ]))
        }
        PassKind::Compute(Dispatch::Indirect { buffer, offset }) => {
            let in_arena = matches!(
                cx.plan.resources[buffer.0 as usize].placement,
                epigraph_graph::plan::Placement::Arena(_)
            );
            match physical(buffer)? {
                Physical::Buffer {
                    buffer: b,
                    offset: base,
                    ..
                } if in_arena => BoundWork::Compute(BoundDispatch::ArenaIndirect {
                    from: (b.clone(), base + offset),
                    args: cx.device.create_buffer(&wgpu::BufferDescriptor {
                        label: Some(&format!("{} indirect args", pass.name)),
                        size: INDIRECT_ARGS_BYTES,
                        usage: wgpu::BufferUsages::INDIRECT | wgpu::BufferUsages::COPY_DST,
                        mapped_at_creation: false,
                    }),
                }),
                Physical::Buffer {
                    buffer: b,
                    offset: base,
                    ..
                } => BoundWork::Compute(BoundDispatch::Indirect(b.clone(), base + offset)),
                Physical::Texture(_) => {
                    return Err(PoolError::Unplaced {
                        name: cx.plan.resources[buffer.0 as usize].name.clone(),
                    }
                    .into())
                }
            }
        }
        PassKind::Fullscreen => BoundWork::Draw {
            vertices: 3,
            instances: 1,
            viewport: pass.viewport,
        },
        PassKind::Render {
            vertices,
            instances,
        } => BoundWork::Draw {
            vertices,
            instances,
            viewport: pass.viewport,
        },
        PassKind::Draw(ref draw) => BoundWork::Mesh {
            geometry: draw.geometry,
            only: draw.only.clone(),
            viewport: pass.viewport,
        },
        PassKind::Copy { from, to, region } => {
            BoundWork::Copy(match (physical(from)?, physical(to)?) {
                (Physical::Texture(a), Physical::Texture(b)) => BoundCopy::Texture {
                    from: a.clone(),
                    to: b.clone(),
                    region,
                },
                (
                    Physical::Buffer {
                        buffer: a,
                        offset: oa,
                        size: sa,
                    },
                    Physical::Buffer {
                        buffer: b,
                        offset: ob,
                        size: sb,
                    },
                ) => BoundCopy::Buffer {
                    from: (a.clone(), oa),
                    to: (b.clone(), ob),
                    size: sa.min(sb),
                },
                // Rejected when the pass was prepared.
                _ => {
                    return Err(PoolError::Unplaced {
                        name: pass.name.clone(),
                    }
                    .into())
                }
            })
        }
    };
    Ok(BoundPass {
        groups,
        colors,
        depth,
        work,
    })
}

fn store_op(store: bool) -> wgpu::StoreOp {
    if store {
        wgpu::StoreOp::Store
    } else {
        wgpu::StoreOp::Discard
    }
}

fn aspect_of(t: &wgpu::Texture) -> wgpu::TextureAspect {
    let f = t.format();
    if f.has_depth_aspect() && f.has_stencil_aspect() {
        wgpu::TextureAspect::DepthOnly
    } else {
        wgpu::TextureAspect::All
    }
}

/// The graph's view where it names one; otherwise sampled bindings see every mip and storage
/// bindings mip 0.
fn binding_view(
    t: &wgpu::Texture,
    kind: &BindingKind,
    view: Option<Subresource>,
) -> wgpu::TextureView {
    let (dimension, mips) = match kind {
        BindingKind::Texture { view, .. } => (*view, None),
        BindingKind::StorageTexture { view, .. } => (*view, Some(1)),
        _ => (wgpu::TextureViewDimension::D2, None),
    };
    t.create_view(&wgpu::TextureViewDescriptor {
        dimension: Some(dimension),
        aspect: aspect_of(t),
        ..subresource_range(view, mips, None)
    })
}

/// Attachments render into the graph's view, or mip 0 of layer 0.
fn attachment_view(t: &wgpu::Texture, view: Option<Subresource>) -> wgpu::TextureView {
    t.create_view(&wgpu::TextureViewDescriptor {
        dimension: Some(wgpu::TextureViewDimension::D2),
        ..subresource_range(view, Some(1), Some(1))
    })
}

/// A descriptor of `view`'s mips and layers, or from mip 0 and layer 0 with the default counts
/// (`None`: every remaining one).
fn subresource_range<'a>(
    view: Option<Subresource>,
    mips: Option<u32>,
    layers: Option<u32>,
) -> wgpu::TextureViewDescriptor<'a> {
    match view {
        Some(v) => wgpu::TextureViewDescriptor {
            base_mip_level: v.base_mip,
            mip_level_count: Some(v.mips),
            base_array_layer: v.base_layer,
            array_layer_count: Some(v.layers),
            ..Default::default()
        },
        None => wgpu::TextureViewDescriptor {
            mip_level_count: mips,
            array_layer_count: layers,
            ..Default::default()
        },
    }
}
