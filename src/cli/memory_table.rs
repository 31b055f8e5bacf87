//! `epigraph plan --memory-table`: technique memory per profile in the slides' form, one row
//! per profile, under `accounting::Accounting::slides()`.

use super::graph_args::{GraphArgs, ParamArgs};
use super::memory_lights::light_share_line;
use epigraph_graph::accounting::{Accounting, TechniqueMemory};
use epigraph_graph::plan::Plan;
use epigraph_graph::{Errors, ParamSet};
use std::fmt::Write;

const MIB: f64 = (1u64 << 20) as f64;

/// One compiled profile and its technique memory.
struct Row {
    profile: String,
    plan: Plan,
    memory: TechniqueMemory,
}

/// The table for `--profile` alone, or for every profile of `--profiles`; `--size` and
/// `--set` apply to every row.
pub fn memory_table(args: &GraphArgs) -> Result<String, Errors> {
    let names = match &args.params.profile {
        Some(name) => vec![name.clone()],
        None => ParamSet::profile_names(&args.params.profiles)?,
    };
    let rule = Accounting::slides();
    let mut rows = Vec::new();
    for name in names {
        let one = GraphArgs {
            graph: args.graph.clone(),
            params: ParamArgs {
                profile: Some(name.clone()),
                ..args.params.clone()
            },
            limits: args.limits.clone(),
            variant: args.variant.clone(),
        };
        let (_, plan) = one.compile()?;
        let memory = rule.technique(&plan);
        rows.push(Row {
            profile: name,
            plan,
            memory,
        });
    }
    Ok(render(&rows))
}

/// Columns: the counted resources in first-seen order, then the totals.
fn render(rows: &[Row]) -> String {
    let mut columns: Vec<String> = Vec::new();
    for row in rows {
        for (id, _) in &row.memory.resources {
            let name = &row.plan.resources[id.0 as usize].name;
            if !columns.contains(name) {
                columns.push(name.clone());
            }
        }
    }
    let mut header = vec!["profile".to_owned(), "screen".to_owned()];
    header.extend(columns.iter().cloned());
    header.extend(["total MiB", "total B", "aliased MiB", "aliased B"].map(String::from));
    let mut lines = vec![header];
    for row in rows {
        let p = &row.plan.params;
        let screen = match (p.get("screen.w"), p.get("screen.h")) {
            (Some(w), Some(h)) => format!("{w}x{h}"),
            _ => "-".to_owned(),
        };
        let mut cells = vec![row.profile.clone(), screen];
        for column in &columns {
            let bytes = row
                .memory
                .resources
                .iter()
                .find(|(id, _)| &row.plan.resources[id.0 as usize].name == column)
                .map(|(_, b)| mib_or_bytes(*b));
            cells.push(bytes.unwrap_or_else(|| "-".to_owned()));
        }
        let (req, alloc) = (row.memory.requested_bytes, row.memory.allocated_bytes);
        cells.push(format!("{:.3}", req as f64 / MIB));
        cells.push(req.to_string());
        cells.push(format!("{:.3}", alloc as f64 / MIB));
        cells.push(alloc.to_string());
        lines.push(cells);
    }
    let mut out = String::from(
        "technique memory (MiB per resource; the frame's back buffer, depth, shadow map, \
         light colour, primitives and camera z left out):\n",
    );
    let widths: Vec<usize> = (0..lines[0].len())
        .map(|c| lines.iter().map(|l| l[c].len()).max().unwrap_or(0))
        .collect();
    for line in &lines {
        let cells: Vec<String> = line
            .iter()
            .zip(&widths)
            .enumerate()
            .map(|(i, (cell, w))| match i {
                0 => format!("{cell:<w$}"),
                _ => format!("{cell:>w$}"),
            })
            .collect();
        let _ = writeln!(out, "{}", cells.join("  "));
    }
    let shares: Vec<String> = rows
        .iter()
        .filter_map(|row| light_share_line(&row.profile, &row.plan))
        .collect();
    if !shares.is_empty() {
        out.push_str("each light's share (its pass set and shadow map, all memory):\n");
        for line in shares {
            let _ = writeln!(out, "{line}");
        }
    }
    out
}

/// MiB to three decimals; a few bytes (indirect arguments, counters) as bytes.
fn mib_or_bytes(bytes: u64) -> String {
    if bytes < 1024 {
        format!("{bytes} B")
    } else {
        format!("{:.3}", bytes as f64 / MIB)
    }
}
