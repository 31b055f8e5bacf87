//! `epigraph plan`: pass order, culled passes, a lifetime timeline, slots and memory.

use super::console::Out;
use super::describe;
use super::graph_args::GraphArgs;
use super::memory_lights::owner;
use super::memory_table::memory_table;
use super::plan_json::plan_json;
use clap::Args;
use epigraph_graph::plan::Plan;
use std::fmt::Write;

/// Arguments of `epigraph plan`.
#[derive(Args, Debug)]
pub struct PlanArgs {
    #[command(flatten)]
    pub graph: GraphArgs,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
    /// Print only the technique-memory table: one row per profile (or --profile's), bytes
    /// per counted resource, the total and what aliasing allocates.
    #[arg(long, conflicts_with = "json")]
    pub memory_table: bool,
}

/// Compiles and prints the plan; the error text lists every problem.
pub fn run(args: &PlanArgs, out: &mut Out) -> Result<(), String> {
    if args.memory_table {
        let table = memory_table(&args.graph).map_err(|e| e.to_string())?;
        out.text(table);
        return Ok(());
    }
    let (_, plan) = args.graph.compile().map_err(|e| e.to_string())?;
    if args.json {
        let text = serde_json::to_string_pretty(&plan_json(&plan)).map_err(|e| e.to_string())?;
        out.line(text);
    } else {
        out.text(plan_text(&plan));
    }
    Ok(())
}

/// The text report.
pub fn plan_text(plan: &Plan) -> String {
    let mut out = String::new();
    let width = plan
        .resources
        .iter()
        .map(|r| r.name.len())
        .chain(plan.passes.iter().map(|p| p.name.len()))
        .max()
        .unwrap_or(4);
    let params: Vec<String> = plan
        .params
        .iter()
        .map(|(k, v)| format!("{k}={v}"))
        .collect();
    let _ = writeln!(out, "params: {}", params.join(" "));
    let _ = writeln!(out, "passes ({}):", plan.passes.len());
    for (i, p) in plan.passes.iter().enumerate() {
        let shader = p
            .shader
            .as_ref()
            .map(|s| format!("{}:{}", s.path.display(), s.entry))
            .unwrap_or_default();
        let _ = writeln!(
            out,
            "  {i:>3} {:<width$}  {:<32} {shader}",
            p.name,
            describe::kind(plan, p)
        );
    }
    let _ = writeln!(out, "culled ({}):", plan.culled.len());
    // The copies of the per-light pass sets past the scene's lights, in one line.
    let lights = plan
        .params
        .get("lights")
        .map_or(usize::MAX, |&n| n as usize);
    let past = |name: &str| owner(name).is_some_and(|k| k >= lights);
    let unused: Vec<usize> = plan
        .culled
        .iter()
        .filter(|c| past(&c.name))
        .filter_map(|c| owner(&c.name))
        .collect();
    if let Some(last) = unused.iter().max() {
        let _ = writeln!(
            out,
            "      {} passes of the light copies {lights} to {last} (past `lights` = {lights})",
            unused.len()
        );
    }
    for c in plan.culled.iter().filter(|c| !past(&c.name)) {
        let _ = writeln!(
            out,
            "      {:<width$}  {}",
            c.name,
            describe::reason(&c.reason)
        );
    }
    let _ = writeln!(out, "timeline (one column per pass; # alive, . idle):");
    for r in &plan.resources {
        let Some(l) = r.lifetime else { continue };
        let row: String = (0..plan.passes.len())
            .map(|i| {
                if i >= l.first && i <= l.last {
                    '#'
                } else {
                    '.'
                }
            })
            .collect();
        let _ = writeln!(
            out,
            "      {:<width$}  {row}  {}",
            r.name,
            describe::placement(r.placement)
        );
    }
    let _ = writeln!(out, "texture slots ({}):", plan.texture_slots.len());
    for (i, s) in plan.texture_slots.iter().enumerate() {
        let names: Vec<&str> = s
            .residents
            .iter()
            .map(|id| plan.resources[id.0 as usize].name.as_str())
            .collect();
        let _ = writeln!(out, "  {i:>3} {:>10} B  {}", s.bytes, names.join(", "));
    }
    let _ = writeln!(
        out,
        "buffer arena: {} B, alignment {}",
        plan.arena.size, plan.arena.alignment
    );
    let _ = writeln!(out, "memory:");
    let _ = writeln!(
        out,
        "      {:<width$}  {:<10} {:<26} {:>10}  {:<9} placement",
        "resource", "role", "descriptor", "bytes", "lifetime"
    );
    for r in &plan.resources {
        let life = r
            .lifetime
            .map(|l| format!("{}..{}", l.first, l.last))
            .unwrap_or_else(|| "-".to_owned());
        let _ = writeln!(
            out,
            "      {:<width$}  {:<10} {:<26} {:>10}  {:<9} {}",
            r.name,
            describe::role(r.role),
            describe::descriptor(r),
            r.bytes,
            life,
            describe::placement(r.placement)
        );
    }
    let m = &plan.memory;
    let figures = [
        ("requested (no aliasing):", m.requested_bytes),
        ("allocated (aliased):    ", m.allocated_bytes),
        ("peak live (lower bound):", m.peak_live_bytes),
        ("imported (host-owned):  ", m.imported_bytes),
    ];
    for (label, bytes) in figures {
        let _ = writeln!(out, "  {label} {}", describe::bytes(bytes));
    }
    out
}
