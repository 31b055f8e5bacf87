//! The compiler: description + parameters -> [`Plan`]. Pure: no I/O, no GPU.

use crate::alias::{assign_offsets, assign_slots, ArenaRequest, Interval, SlotRequest};
use crate::error::Errors;
use crate::fit::check_fit;
use crate::flat::GraphDesc;
use crate::formats::texture_bytes;
use crate::limits::Limits;
use crate::order::schedule;
use crate::params::{resolve as resolve_params, ParamSet};
use crate::plan::{
    Access, Arena, BufferUsages, CullReason, CulledPass, Lifetime, MemoryReport, Pass, Placement,
    Plan, Resource, ResourceDesc, ResourceId, Role, TextureDesc, TextureSlot, TextureUsages,
};
use crate::resolve::{resolve, Declared};
use std::collections::HashSet;
use std::path::Path;

/// Alignment of every sub-allocation of the buffer arena (wgpu's storage offset alignment).
pub const ARENA_ALIGNMENT: u64 = 256;

/// Compiles a flattened description under parameter overrides into a plan that fits wgpu's
/// default limits, reporting every error found.
pub fn compile(desc: &GraphDesc, params: &ParamSet) -> Result<Plan, Errors> {
    compile_with(desc, params, &Limits::default())
}

/// Compiles a flattened description under parameter overrides into a plan that fits
/// `limits`, reporting every error found.
pub fn compile_with(desc: &GraphDesc, params: &ParamSet, limits: &Limits) -> Result<Plan, Errors> {
    let values = resolve_params(desc, params)?;
    let resolution = resolve(desc, &values, limits)?;
    let declared = &resolution.resources;
    let mut culled = Vec::new();
    let mut enabled = Vec::new();
    for r in resolution.passes {
        match r.disabled_by {
            Some(condition) => culled.push(CulledPass {
                id: r.pass.id,
                name: r.pass.name,
                reason: CullReason::Disabled { condition },
            }),
            None => enabled.push(r.pass),
        }
    }
    check_exports_written(declared, &enabled, desc)?;
    let sched = schedule(&enabled, declared)?;
    culled.extend(sched.culled.iter().map(|&i| CulledPass {
        id: enabled[i].id,
        name: enabled[i].name.clone(),
        reason: CullReason::NoConsumer,
    }));
    let mut scheduled: Vec<Option<Pass>> = enabled.into_iter().map(Some).collect();
    let mut cached_outputs = HashSet::new();
    let mut passes: Vec<Pass> = sched
        .order
        .iter()
        .filter_map(|&i| scheduled[i].take())
        .map(|mut p| {
            p.cached = is_cached(&p, declared, &cached_outputs);
            if p.cached {
                cached_outputs.extend(
                    p.uses
                        .iter()
                        .filter(|u| u.access.writes())
                        .map(|u| u.resource.0),
                );
            }
            p
        })
        .collect();
    culled.sort_by_key(|c| c.id);
    let mut resources = lifetimes_and_usage(declared, &passes);
    set_store_flags(&mut passes, &resources);
    let (texture_slots, arena) = place(&mut resources, passes.len());
    let memory = memory_report(&resources, &texture_slots, &arena, passes.len());
    check_fit(&resources, declared, &arena, &memory, limits)?;
    let mut uniforms: Vec<String> = passes
        .iter()
        .flat_map(|p| p.uniforms.iter().map(|u| u.block.clone()))
        .collect();
    uniforms.sort();
    uniforms.dedup();
    Ok(Plan {
        params: values,
        features: resolution.features,
        uniforms,
        geometry: resolution.geometry,
        resources,
        passes,
        culled,
        texture_slots,
        arena,
        memory,
    })
}

/// Loads a graph file (subgraphs included) and compiles it for wgpu's default limits.
pub fn load_and_compile(path: &Path, params: &ParamSet) -> Result<Plan, Errors> {
    load_and_compile_with(path, params, &Limits::default())
}

/// Loads a graph file (subgraphs included) and compiles it for `limits`.
pub fn load_and_compile_with(
    path: &Path,
    params: &ParamSet,
    limits: &Limits,
) -> Result<Plan, Errors> {
    compile_with(&crate::load::load(path)?, params, limits)
}

fn check_exports_written(
    resources: &[Declared],
    enabled: &[Pass],
    desc: &GraphDesc,
) -> Result<(), Errors> {
    let mut errors = Errors::default();
    for e in &desc.exports {
        let Some(r) = resources.iter().position(|r| r.name == e.value) else {
            continue;
        };
        let id = ResourceId(r as u32);
        let written = enabled
            .iter()
            .any(|p| p.uses.iter().any(|u| u.resource == id && u.access.writes()));
        if !written && resources[r].role != Role::Import {
            errors.push(crate::error::GraphError::at(
                &e.location,
                format!(
                    "export `{}` is written by no enabled pass (expected a pass with a writing \
                     access to it)",
                    e.value
                ),
            ));
        }
    }
    errors.into_result(())
}

fn texture_usage(a: &Access) -> TextureUsages {
    match a {
        Access::Sampled | Access::Filtered => TextureUsages::TEXTURE_BINDING,
        Access::StorageRead | Access::StorageWrite | Access::StorageReadWrite => {
            TextureUsages::STORAGE_BINDING
        }
        Access::Color { .. } | Access::Depth { .. } => TextureUsages::RENDER_ATTACHMENT,
        Access::CopySrc => TextureUsages::COPY_SRC,
        Access::CopyDst | Access::CopyDstRegion => TextureUsages::COPY_DST,
        Access::Indirect => TextureUsages::empty(),
    }
}

fn buffer_usage(a: &Access) -> BufferUsages {
    match a {
        Access::StorageRead | Access::StorageWrite | Access::StorageReadWrite => {
            BufferUsages::STORAGE
        }
        Access::Indirect => BufferUsages::INDIRECT,
        Access::CopySrc => BufferUsages::COPY_SRC,
        Access::CopyDst | Access::CopyDstRegion => BufferUsages::COPY_DST,
        _ => BufferUsages::empty(),
    }
}

/// First and last use over the live order, and usage flags from every live access; exports
/// are also copy sources so the host can read them back.
fn lifetimes_and_usage(declared: &[Declared], passes: &[Pass]) -> Vec<Resource> {
    let mut out: Vec<Resource> = declared
        .iter()
        .enumerate()
        .map(|(i, d)| Resource {
            id: ResourceId(i as u32),
            name: d.name.clone(),
            origin: d.origin.clone(),
            role: d.role,
            desc: d.desc.clone(),
            lifetime: None,
            bytes: d.bytes,
            placement: Placement::Unused,
        })
        .collect();
    for (index, pass) in passes.iter().enumerate() {
        for u in &pass.uses {
            let r = &mut out[u.resource.0 as usize];
            r.lifetime = Some(match r.lifetime {
                None => Lifetime {
                    first: index,
                    last: index,
                },
                Some(l) => Lifetime {
                    first: l.first,
                    last: index,
                },
            });
            match &mut r.desc {
                ResourceDesc::Texture(t) => t.usage |= texture_usage(&u.access),
                ResourceDesc::Buffer(b) => b.usage |= buffer_usage(&u.access),
            }
        }
    }
    for (r, d) in out.iter_mut().zip(declared) {
        if d.exported && r.lifetime.is_some() {
            match &mut r.desc {
                ResourceDesc::Texture(t) => t.usage |= TextureUsages::COPY_SRC,
                ResourceDesc::Buffer(b) => b.usage |= BufferUsages::COPY_SRC,
            }
        }
    }
    out
}

/// An attachment is stored when a later pass reads it, or when the frame hands it on
/// (imports, exports, history).
fn set_store_flags(passes: &mut [Pass], resources: &[Resource]) {
    let reads_after = |passes: &[Pass], index: usize, r: ResourceId| {
        passes[index + 1..]
            .iter()
            .any(|p| p.uses.iter().any(|u| u.resource == r && u.access.reads()))
    };
    for index in 0..passes.len() {
        for k in 0..passes[index].uses.len() {
            let r = passes[index].uses[k].resource;
            let kept = resources[r.0 as usize].role != Role::Transient;
            let store = kept || reads_after(passes, index, r);
            match &mut passes[index].uses[k].access {
                Access::Color { store: s, .. } | Access::Depth { store: s, .. } => *s = store,
                _ => {}
            }
        }
    }
}

/// The range a resource's memory must be kept: its uses, or the whole frame when it outlives
/// the frame.
fn kept_interval(r: &Resource, pass_count: usize) -> Option<Interval> {
    let l = r.lifetime?;
    Some(match r.role {
        Role::Export | Role::History => Interval {
            first: 0,
            last: pass_count.saturating_sub(1),
        },
        _ => Interval {
            first: l.first,
            last: l.last,
        },
    })
}

fn class_of(t: &TextureDesc) -> TextureDesc {
    TextureDesc {
        usage: TextureUsages::empty(),
        ..t.clone()
    }
}

/// Assigns texture slots and arena offsets to every live, non-imported resource.
fn place(resources: &mut [Resource], pass_count: usize) -> (Vec<TextureSlot>, Arena) {
    let mut tex = Vec::new();
    let mut tex_requests = Vec::new();
    let mut buf = Vec::new();
    let mut buf_requests = Vec::new();
    for (i, r) in resources.iter_mut().enumerate() {
        let Some(live) = kept_interval(r, pass_count) else {
            continue;
        };
        if r.role == Role::Import {
            r.placement = Placement::Imported;
            continue;
        }
        let dedicated = r.role != Role::Transient;
        match &r.desc {
            ResourceDesc::Texture(t) => {
                tex.push(i);
                tex_requests.push(SlotRequest {
                    class: class_of(t),
                    live,
                    dedicated,
                });
            }
            ResourceDesc::Buffer(b) => {
                buf.push(i);
                buf_requests.push(ArenaRequest {
                    size: b.size,
                    live,
                    dedicated,
                });
            }
        }
    }
    let slot_of = assign_slots_by_class(&tex_requests);
    let count = slot_of.iter().map(|s| s + 1).max().unwrap_or(0);
    let mut slots: Vec<Option<TextureSlot>> = vec![None; count];
    let mut by_first: Vec<(usize, usize)> = tex
        .iter()
        .zip(&tex_requests)
        .map(|(&i, req)| (req.live.first, i))
        .collect();
    by_first.sort();
    for (_, i) in by_first {
        let k = tex.iter().position(|&t| t == i).unwrap_or(0);
        let s = slot_of[k];
        let ResourceDesc::Texture(t) = &resources[i].desc else {
            continue;
        };
        let slot = slots[s].get_or_insert_with(|| TextureSlot {
            desc: class_of(t),
            residents: Vec::new(),
            bytes: texture_bytes(t.format, t.dimension, t.size, t.mip_level_count),
        });
        slot.desc.usage |= t.usage;
        slot.residents.push(resources[i].id);
        resources[i].placement = Placement::TextureSlot(s);
    }
    let (offsets, size) = assign_offsets(&buf_requests, ARENA_ALIGNMENT);
    let mut usage = BufferUsages::empty();
    for (k, &i) in buf.iter().enumerate() {
        resources[i].placement = Placement::Arena(offsets[k]);
        if let ResourceDesc::Buffer(b) = &resources[i].desc {
            usage |= b.usage;
        }
    }
    let arena = Arena {
        size,
        alignment: ARENA_ALIGNMENT,
        usage,
    };
    (slots.into_iter().flatten().collect(), arena)
}

fn assign_slots_by_class(requests: &[SlotRequest<TextureDesc>]) -> Vec<usize> {
    // TextureDesc has no Hash (usage flags aside it is plain data): key classes by index.
    let mut classes: Vec<TextureDesc> = Vec::new();
    let keyed: Vec<SlotRequest<usize>> = requests
        .iter()
        .map(|r| {
            let class = classes
                .iter()
                .position(|c| *c == r.class)
                .unwrap_or_else(|| {
                    classes.push(r.class.clone());
                    classes.len() - 1
                });
            SlotRequest {
                class,
                live: r.live,
                dedicated: r.dedicated,
            }
        })
        .collect();
    assign_slots(&keyed)
}

fn memory_report(
    resources: &[Resource],
    slots: &[TextureSlot],
    arena: &Arena,
    pass_count: usize,
) -> MemoryReport {
    let mut report = MemoryReport::default();
    let mut live_at = vec![0u64; pass_count];
    for r in resources {
        let Some(live) = kept_interval(r, pass_count) else {
            continue;
        };
        if r.role == Role::Import {
            report.imported_bytes = report.imported_bytes.saturating_add(r.bytes);
            continue;
        }
        report.requested_bytes = report.requested_bytes.saturating_add(r.bytes);
        for bytes in &mut live_at[live.first..=live.last] {
            *bytes = bytes.saturating_add(r.bytes);
        }
    }
    report.allocated_bytes = slots
        .iter()
        .map(|s| s.bytes)
        .fold(arena.size, u64::saturating_add);
    report.peak_live_bytes = live_at.into_iter().max().unwrap_or(0);
    report
}

/// Whether a pass's output is a function of its uniforms and of earlier cached passes'
/// outputs alone, kept across frames: it writes only history resources and reads only what
/// cached passes before it wrote (a table built from another table).
fn is_cached(p: &Pass, resources: &[Declared], cached_outputs: &HashSet<u32>) -> bool {
    let history = |u: &crate::plan::Use| resources[u.resource.0 as usize].role == Role::History;
    p.uses.iter().any(|u| u.access.writes())
        && p.uses
            .iter()
            .all(|u| match (u.access.reads(), u.access.writes()) {
                (false, true) => history(u),
                (true, false) => cached_outputs.contains(&u.resource.0),
                _ => false,
            })
}
