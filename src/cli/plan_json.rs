//! The plan as JSON: passes, culled, resources, texture slots, arena, memory.

use super::describe;
use epigraph_graph::formats::format_name;
use epigraph_graph::plan::{CullReason, Placement, Plan, ResourceDesc};
use serde_json::{json, Value};

/// Everything `epigraph plan --json` prints.
pub fn plan_json(plan: &Plan) -> Value {
    let passes: Vec<Value> = plan
        .passes
        .iter()
        .enumerate()
        .map(|(i, p)| {
            json!({
                "index": i,
                "name": p.name,
                "stage": p.stage,
                "kind": describe::kind(plan, p),
                "shader": p.shader.as_ref().map(|s| s.path.display().to_string()),
                "entry": p.shader.as_ref().map(|s| s.entry.clone()),
                "uniforms": p.uniforms,
                "uses": p.uses.iter().map(|u| json!({
                    "resource": plan.resources[u.resource.0 as usize].name,
                    "local_name": u.local_name,
                    "access": describe::access(&u.access),
                })).collect::<Vec<_>>(),
            })
        })
        .collect();
    let culled: Vec<Value> = plan
        .culled
        .iter()
        .map(|c| {
            let condition = match &c.reason {
                CullReason::Disabled { condition } => Some(condition.clone()),
                CullReason::NoConsumer => None,
            };
            json!({
                "name": c.name,
                "reason": match c.reason {
                    CullReason::Disabled { .. } => "disabled",
                    CullReason::NoConsumer => "no_consumer",
                },
                "condition": condition,
            })
        })
        .collect();
    let resources: Vec<Value> = plan
        .resources
        .iter()
        .map(|r| {
            let (slot, offset) = match r.placement {
                Placement::TextureSlot(s) => (Some(s), None),
                Placement::Arena(o) => (None, Some(o)),
                _ => (None, None),
            };
            let (kind, format, size) = match &r.desc {
                ResourceDesc::Texture(t) => ("texture", Some(format_name(t.format)), json!(t.size)),
                ResourceDesc::Buffer(b) => ("buffer", None, json!(b.size)),
            };
            json!({
                "name": r.name,
                "kind": kind,
                "role": describe::role(r.role),
                "format": format,
                "size": size,
                "bytes": r.bytes,
                "first_use": r.lifetime.map(|l| l.first),
                "last_use": r.lifetime.map(|l| l.last),
                "placement": describe::placement(r.placement),
                "slot": slot,
                "arena_offset": offset,
            })
        })
        .collect();
    let slots: Vec<Value> = plan
        .texture_slots
        .iter()
        .enumerate()
        .map(|(i, s)| {
            json!({
                "slot": i,
                "format": format_name(s.desc.format),
                "size": s.desc.size,
                "bytes": s.bytes,
                "residents": s.residents.iter()
                    .map(|id| plan.resources[id.0 as usize].name.clone())
                    .collect::<Vec<_>>(),
            })
        })
        .collect();
    json!({
        "params": plan.params,
        "passes": passes,
        "culled": culled,
        "resources": resources,
        "texture_slots": slots,
        "arena": { "size": plan.arena.size, "alignment": plan.arena.alignment },
        "memory": {
            "requested_bytes": plan.memory.requested_bytes,
            "allocated_bytes": plan.memory.allocated_bytes,
            "peak_live_bytes": plan.memory.peak_live_bytes,
            "imported_bytes": plan.memory.imported_bytes,
        },
    })
}
