//! `epigraph dot`: Graphviz DOT of passes and resources. Culled passes are grey; resources
//! are coloured by physical slot (one colour per texture slot, one for the buffer arena).

use super::console::Out;
use super::describe;
use super::graph_args::GraphArgs;
use super::output::{check_output, write_file, Kind};
use clap::Args;
use epigraph_graph::flat::{DispatchDef, PassKindDef, UseKind};
use epigraph_graph::plan::{Placement, Plan};
use epigraph_graph::GraphDesc;
use std::fmt::Write;
use std::path::PathBuf;

/// Arguments of `epigraph dot`.
#[derive(Args, Debug)]
pub struct DotArgs {
    #[command(flatten)]
    pub graph: GraphArgs,
    /// Write to this file instead of standard output.
    #[arg(long, short)]
    pub output: Option<PathBuf>,
}

/// Compiles and writes DOT.
pub fn run(args: &DotArgs, out: &mut Out) -> Result<(), String> {
    if let Some(path) = &args.output {
        check_output("--output", path, Kind::Dot)?;
    }
    let (desc, plan) = args.graph.compile().map_err(|e| e.to_string())?;
    let text = dot(&desc, &plan);
    match &args.output {
        Some(path) => write_file(path, text),
        None => {
            out.text(text);
            Ok(())
        }
    }
}

const PALETTE: [&str; 12] = [
    "lightblue",
    "palegreen",
    "lightpink",
    "khaki",
    "plum",
    "lightsalmon",
    "aquamarine",
    "thistle",
    "wheat",
    "lightcyan",
    "darkseagreen1",
    "peachpuff",
];

/// A DOT string: backslashes and quotes escaped, line breaks as `\n`.
fn quote(s: &str) -> String {
    let escaped = s
        .replace('\\', "\\\\")
        .replace('"', "\\\"")
        .replace('\n', "\\n");
    format!("\"{escaped}\"")
}

/// The DOT text.
pub fn dot(desc: &GraphDesc, plan: &Plan) -> String {
    let mut out = String::from("digraph plan {\n  rankdir=LR;\n  node [fontname=\"Helvetica\"];\n");
    for r in &plan.resources {
        let (fill, slot) = match r.placement {
            Placement::TextureSlot(s) => (PALETTE[s % PALETTE.len()], format!("slot {s}")),
            Placement::Arena(o) => ("lightgoldenrod", format!("arena @{o}")),
            Placement::Imported => ("white", "imported".to_owned()),
            Placement::Unused => ("grey90", "unused".to_owned()),
        };
        let life = r
            .lifetime
            .map_or("-".to_owned(), |l| format!("{}..{}", l.first, l.last));
        let label = format!(
            "{}\n{}\n{} B, {slot}, passes {life}",
            r.name,
            describe::descriptor(r),
            r.bytes
        );
        let _ = writeln!(
            out,
            "  {} [shape=ellipse, style=filled, fillcolor={fill}, label={}];",
            quote(&format!("r:{}", r.name)),
            quote(&label)
        );
    }
    for (i, p) in plan.passes.iter().enumerate() {
        let label = format!("{i}: {}\n{}", p.name, describe::kind(plan, p));
        let node = quote(&format!("p:{}", p.name));
        let _ = writeln!(out, "  {node} [shape=box, label={}];", quote(&label));
        for u in &p.uses {
            let r = quote(&format!("r:{}", plan.resources[u.resource.0 as usize].name));
            if u.access.reads() {
                let _ = writeln!(out, "  {r} -> {node};");
            }
            if u.access.writes() {
                let _ = writeln!(out, "  {node} -> {r};");
            }
        }
    }
    for c in &plan.culled {
        let node = quote(&format!("p:{}", c.name));
        let label = format!("{}\n{}", c.name, describe::reason(&c.reason));
        let _ = writeln!(
            out,
            "  {node} [shape=box, style=\"filled,dashed\", fillcolor=grey85, fontcolor=grey40, label={}];",
            quote(&label)
        );
        let Some(p) = desc.passes.get(c.id.0 as usize) else {
            continue;
        };
        for (name, reads, writes) in culled_uses(&p.kind, &p.uses) {
            let r = quote(&format!("r:{name}"));
            if reads {
                let _ = writeln!(out, "  {r} -> {node} [color=grey70, style=dashed];");
            }
            if writes {
                let _ = writeln!(out, "  {node} -> {r} [color=grey70, style=dashed];");
            }
        }
    }
    out.push_str("}\n");
    out
}

/// Resource names a culled pass touches, with whether it reads and writes them.
fn culled_uses(
    kind: &PassKindDef,
    uses: &[epigraph_graph::flat::UseDef],
) -> Vec<(String, bool, bool)> {
    let mut out: Vec<(String, bool, bool)> = uses
        .iter()
        .filter_map(|u| {
            let (reads, writes) = match &u.kind {
                UseKind::Uniform => return None,
                UseKind::Sampled | UseKind::Filtered | UseKind::StorageRead => (true, false),
                UseKind::StorageWrite => (false, true),
                UseKind::StorageReadWrite => (true, true),
                UseKind::Color(load) => (
                    matches!(load, epigraph_graph::schema::ColorLoad::Load),
                    true,
                ),
                UseKind::Depth(load, write) => (
                    matches!(load, epigraph_graph::schema::DepthLoad::Load),
                    *write == epigraph_graph::schema::DepthWrite::ReadWrite,
                ),
            };
            Some((u.name.full.clone(), reads, writes))
        })
        .collect();
    match kind {
        PassKindDef::Compute(DispatchDef::Indirect(b, _)) => {
            out.push((b.full.clone(), true, false))
        }
        PassKindDef::Copy { from, to, .. } => {
            out.push((from.full.clone(), true, false));
            out.push((to.full.clone(), false, true));
        }
        _ => {}
    }
    out
}
