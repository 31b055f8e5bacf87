//! Recording passes into an encoder: a labelled compute or render pass per plan pass,
//! copies, and the timestamp writes around each pass.

use crate::bind::{BoundCopy, BoundDispatch, BoundPass, BoundWork, INDIRECT_ARGS_BYTES};
use crate::bind_cache::BindCache;
use crate::clock::Instant;
use crate::geometry::Stored;
use crate::pipelines::{BuiltPipeline, Pipeline};
use crate::prepare::PreparedPass;
use crate::timestamps::TimingRing;
use epigraph_graph::plan::{Plan, Rect};
use std::collections::BTreeMap;

/// Inputs of recording.
pub(crate) struct RecordContext<'a> {
    /// The plan.
    pub(crate) plan: &'a Plan,
    /// Per-pass load-time data.
    pub(crate) prepared: &'a [PreparedPass],
    /// Per-pass bind groups and attachments, brought up to date.
    pub(crate) bound: &'a BindCache,
    /// The pipeline cache.
    pub(crate) pipelines: &'a [BuiltPipeline],
    /// Timestamp queries and the frame's slot among them, if timed.
    pub(crate) timestamps: Option<(&'a TimingRing, usize)>,
    /// Passes not recorded this frame (cached passes whose inputs did not change).
    pub(crate) skip: &'a [bool],
    /// Host geometry by name.
    pub(crate) geometry: &'a BTreeMap<String, Stored>,
}

/// Records the passes `range` of the plan order into `encoder`; each pass's CPU record time
/// in µs (0 for a skipped pass). A pass not bound yet is an error of the caller: it is left
/// out.
pub(crate) fn record_range(
    cx: &RecordContext,
    encoder: &mut wgpu::CommandEncoder,
    range: std::ops::Range<usize>,
) -> Vec<f64> {
    let mut cpu_us = Vec::with_capacity(range.len());
    for i in range {
        let bound = match cx.bound.bound(i) {
            Some(b) if !cx.skip.get(i).copied().unwrap_or(false) => b,
            _ => {
                cpu_us.push(0.0);
                continue;
            }
        };
        let start = Instant::now();
        let label = cx.plan.passes[i].name.as_str();
        let queries = cx
            .timestamps
            .and_then(|(ring, slot)| ring.queries_of(slot, i));
        let pipeline = cx.prepared[i].pipeline.map(|p| &cx.pipelines[p].pipeline);
        match (&bound.work, pipeline) {
            (BoundWork::Compute(dispatch), Some(Pipeline::Compute(pipeline))) => {
                if let BoundDispatch::ArenaIndirect { from, args } = dispatch {
                    encoder.copy_buffer_to_buffer(&from.0, from.1, args, 0, INDIRECT_ARGS_BYTES);
                }
                let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                    label: Some(label),
                    timestamp_writes: queries.map(|(query_set, b, e)| {
                        wgpu::ComputePassTimestampWrites {
                            query_set,
                            beginning_of_pass_write_index: Some(b),
                            end_of_pass_write_index: Some(e),
                        }
                    }),
                });
                pass.set_pipeline(pipeline);
                for (g, group) in bound.groups.iter().enumerate() {
                    pass.set_bind_group(g as u32, group, &[]);
                }
                match dispatch {
                    BoundDispatch::Direct([x, y, z]) => pass.dispatch_workgroups(*x, *y, *z),
                    BoundDispatch::Indirect(buffer, offset) => {
                        pass.dispatch_workgroups_indirect(buffer, *offset)
                    }
                    BoundDispatch::ArenaIndirect { args, .. } => {
                        pass.dispatch_workgroups_indirect(args, 0)
                    }
                }
            }
            (
                BoundWork::Draw {
                    vertices,
                    instances,
                    viewport,
                },
                Some(Pipeline::Render(pipeline)),
            ) => {
                let mut pass = begin_draw(encoder, bound, label, queries, pipeline, *viewport);
                pass.set_pipeline(pipeline);
                pass.draw(0..*vertices, 0..*instances);
            }
            (
                BoundWork::Mesh {
                    geometry,
                    only,
                    viewport,
                },
                Some(Pipeline::Render(pipeline)),
            ) => {
                // Frames start only once every drawn geometry is set.
                let Some(stored) = cx.geometry.get(&cx.plan.geometry[*geometry].name) else {
                    cpu_us.push(0.0);
                    continue;
                };
                let mut pass = begin_draw(encoder, bound, label, queries, pipeline, *viewport);
                for (slot, &attribute) in cx.prepared[i].vertex_slots.iter().enumerate() {
                    pass.set_vertex_buffer(slot as u32, stored.attributes[attribute].slice(..));
                }
                if let Some((buffer, format)) = &stored.index {
                    pass.set_index_buffer(buffer.slice(..), *format);
                }
                let selected = stored
                    .draws
                    .iter()
                    .filter(|d| only.as_ref().is_none_or(|tag| d.tags.contains(tag)));
                for d in selected {
                    let range = d.first..d.first + d.count;
                    match stored.index {
                        Some(_) => pass.draw_indexed(range, d.base_vertex, d.instances.clone()),
                        None => pass.draw(range, d.instances.clone()),
                    }
                }
            }
            (BoundWork::Copy(copy), _) => {
                encoder.push_debug_group(label);
                record_copy(encoder, copy);
                encoder.pop_debug_group();
            }
            // Prepare pairs compute work with compute pipelines and draws with render ones.
            _ => {}
        }
        cpu_us.push(start.elapsed().as_secs_f64() * 1e6);
    }
    cpu_us
}

/// Begins a pass's render pass on its attachments with its pipeline, bind groups and
/// viewport set.
fn begin_draw<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    bound: &BoundPass,
    label: &str,
    queries: Option<(&wgpu::QuerySet, u32, u32)>,
    pipeline: &wgpu::RenderPipeline,
    viewport: Option<Rect>,
) -> wgpu::RenderPass<'e> {
    let colors: Vec<Option<wgpu::RenderPassColorAttachment>> = bound
        .colors
        .iter()
        .map(|(view, ops)| {
            Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: *ops,
            })
        })
        .collect();
    let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &colors,
        depth_stencil_attachment: bound.depth.as_ref().map(|(view, ops)| {
            wgpu::RenderPassDepthStencilAttachment {
                view,
                depth_ops: Some(*ops),
                stencil_ops: None,
            }
        }),
        timestamp_writes: queries.map(|(query_set, b, e)| wgpu::RenderPassTimestampWrites {
            query_set,
            beginning_of_pass_write_index: Some(b),
            end_of_pass_write_index: Some(e),
        }),
        occlusion_query_set: None,
        multiview_mask: None,
    });
    pass.set_pipeline(pipeline);
    for (g, group) in bound.groups.iter().enumerate() {
        pass.set_bind_group(g as u32, group, &[]);
    }
    if let Some(r) = viewport {
        let (x, y, w, h) = (r.x as f32, r.y as f32, r.width as f32, r.height as f32);
        pass.set_viewport(x, y, w, h, 0.0, 1.0);
        // Rasterisers may touch texels just outside the viewport; the scissor may not.
        pass.set_scissor_rect(r.x, r.y, r.width, r.height);
    }
    pass.forget_lifetime()
}

fn record_copy(encoder: &mut wgpu::CommandEncoder, copy: &BoundCopy) {
    match copy {
        BoundCopy::Texture {
            from,
            to,
            region: Some(r),
        } => {
            let at = |texture| wgpu::TexelCopyTextureInfo {
                texture,
                mip_level: 0,
                origin: wgpu::Origin3d {
                    x: r.x,
                    y: r.y,
                    z: 0,
                },
                aspect: wgpu::TextureAspect::All,
            };
            let size = wgpu::Extent3d {
                width: r.width,
                height: r.height,
                depth_or_array_layers: 1,
            };
            encoder.copy_texture_to_texture(at(from), at(to), size);
        }
        BoundCopy::Texture {
            from,
            to,
            region: None,
        } => {
            for mip in 0..from.mip_level_count().min(to.mip_level_count()) {
                let size = from.size().mip_level_size(mip, from.dimension());
                encoder.copy_texture_to_texture(
                    wgpu::TexelCopyTextureInfo {
                        texture: from,
                        mip_level: mip,
                        origin: wgpu::Origin3d::ZERO,
                        aspect: wgpu::TextureAspect::All,
                    },
                    wgpu::TexelCopyTextureInfo {
                        texture: to,
                        mip_level: mip,
                        origin: wgpu::Origin3d::ZERO,
                        aspect: wgpu::TextureAspect::All,
                    },
                    size,
                );
            }
        }
        BoundCopy::Buffer { from, to, size } => {
            encoder.copy_buffer_to_buffer(&from.0, from.1, &to.0, to.1, *size)
        }
    }
}
