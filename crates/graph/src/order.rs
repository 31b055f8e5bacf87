//! Dependencies between passes, culling and the stable topological order.
//!
//! Per resource, each write starts a new version. A read sees the version of the latest
//! earlier writer in declaration order; with none, an imported or history resource's
//! initial contents, otherwise the frame's final version (its last writer), so a consumer
//! may be declared before its producers. Each writer waits for every reader of the version it replaces
//! (write-after-read), and consecutive writers must be ordered by some path. A write of some
//! of a texture's mips or layers keeps the rest: it waits for the previous writer as a read
//! would.

use crate::error::{Errors, GraphError};
use crate::plan::{Pass, ResourceId};
use crate::resolve::Declared;
use petgraph::algo::{has_path_connecting, tarjan_scc};
use petgraph::graph::{DiGraph, NodeIndex};
use petgraph::visit::EdgeRef;
use petgraph::Direction;
use std::collections::VecDeque;

/// Why one pass waits for another.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Edge {
    /// The later pass reads what the earlier one wrote.
    Data(ResourceId),
    /// The later pass overwrites what the earlier one read.
    Order(ResourceId),
}

impl Edge {
    fn resource(self) -> ResourceId {
        match self {
            Edge::Data(r) | Edge::Order(r) => r,
        }
    }
}

/// The live passes in execution order and the culled ones, as indices into the input.
pub(crate) struct Schedule {
    pub order: Vec<usize>,
    pub culled: Vec<usize>,
}

/// Orders `passes` (the enabled ones, in declaration order).
pub(crate) fn schedule(passes: &[Pass], resources: &[Declared]) -> Result<Schedule, Errors> {
    let mut errors = Errors::default();
    let mut graph: DiGraph<usize, Edge> = DiGraph::new();
    let nodes: Vec<NodeIndex> = (0..passes.len()).map(|i| graph.add_node(i)).collect();
    let mut write_pairs = Vec::new();
    for (r, resource) in resources.iter().enumerate() {
        let id = ResourceId(r as u32);
        add_resource_edges(
            id,
            resource,
            passes,
            &mut graph,
            &nodes,
            &mut write_pairs,
            &mut errors,
        );
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    if let Some(cycle) = find_cycle(&graph) {
        let text: Vec<String> = cycle
            .windows(2)
            .map(|w| {
                let (a, b) = (w[0], w[1]);
                let edge = graph
                    .edges_connecting(nodes[a], nodes[b])
                    .next()
                    .map(|e| *e.weight());
                let via = edge.map_or(String::new(), |e| {
                    resources[e.resource().0 as usize].name.clone()
                });
                format!("`{}` -({via})->", passes[a].name)
            })
            .collect();
        let first = cycle[0];
        errors.push(GraphError::at(
            &passes[first].origin,
            format!(
                "cycle between passes: {} `{}`",
                text.join(" "),
                passes[first].name
            ),
        ));
        return Err(errors);
    }
    for (r, a, b) in write_pairs {
        if !has_path_connecting(&graph, nodes[a], nodes[b], None) {
            let name = &resources[r.0 as usize].name;
            let at = passes[b]
                .uses
                .iter()
                .find(|u| u.resource == r)
                .map_or(&passes[b].origin, |u| &u.origin);
            errors.push(GraphError::at(
                at,
                format!(
                    "`{name}` is written by `{}` and by `{}` with no order between them \
                     (`{}` neither reads `{name}` nor depends on `{}`)",
                    passes[a].name, passes[b].name, passes[b].name, passes[a].name
                ),
            ));
        }
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    let live = live_passes(passes, resources, &graph, &nodes);
    let order = stable_toposort(&graph, &nodes, &live);
    let culled = (0..passes.len()).filter(|&i| !live[i]).collect();
    Ok(Schedule { order, culled })
}

#[allow(clippy::too_many_arguments)]
fn add_resource_edges(
    id: ResourceId,
    resource: &Declared,
    passes: &[Pass],
    graph: &mut DiGraph<usize, Edge>,
    nodes: &[NodeIndex],
    write_pairs: &mut Vec<(ResourceId, usize, usize)>,
    errors: &mut Errors,
) {
    // One event per pass: whether any of its accesses reads or writes the resource, and
    // whether a write leaves part of it as it was (mips or layers it does not see).
    let events: Vec<(usize, bool, bool, bool, &crate::plan::Use)> = passes
        .iter()
        .enumerate()
        .filter_map(|(i, p)| {
            let mine: Vec<&crate::plan::Use> = p.uses.iter().filter(|u| u.resource == id).collect();
            let first = *mine.first()?;
            let reads = mine.iter().any(|u| u.access.reads());
            let writes = mine.iter().any(|u| u.access.writes());
            let keeps = mine.iter().any(|u| u.writes_part(&resource.desc));
            Some((i, reads, writes, keeps, first))
        })
        .collect();
    let writers: Vec<usize> = events.iter().filter(|e| e.2).map(|e| e.0).collect();
    // readers[k]: passes reading version k (0 = initial contents, k = writers[k-1]'s output).
    let mut readers: Vec<Vec<usize>> = vec![Vec::new(); writers.len() + 1];
    let mut written = 0usize;
    for &(p, reads, writes, keeps, u) in &events {
        if reads || keeps {
            if written > 0 {
                graph.add_edge(nodes[writers[written - 1]], nodes[p], Edge::Data(id));
                readers[written].push(p);
            } else if resource.has_initial_contents() {
                readers[0].push(p);
            } else if !reads {
                // A partial write before any other: the rest has no contents to keep.
            } else if writes || writers.is_empty() {
                errors.push(GraphError::at(
                    &u.origin,
                    format!(
                        "pass `{}` reads `{}`, but no pass writes it before{} and it is not \
                         imported (or history)",
                        passes[p].name,
                        resource.name,
                        if writers.is_empty() { " or after" } else { "" }
                    ),
                ));
            } else {
                let last = writers.len();
                graph.add_edge(nodes[writers[last - 1]], nodes[p], Edge::Data(id));
                readers[last].push(p);
            }
        }
        if writes {
            written += 1;
        }
    }
    for (k, &w) in writers.iter().enumerate() {
        for &r in &readers[k] {
            if r != w {
                graph.add_edge(nodes[r], nodes[w], Edge::Order(id));
            }
        }
        if k > 0 {
            write_pairs.push((id, writers[k - 1], w));
        }
    }
}

/// A cycle as pass indices, first == last, starting at its smallest pass.
fn find_cycle(graph: &DiGraph<usize, Edge>) -> Option<Vec<usize>> {
    let scc = tarjan_scc(graph)
        .into_iter()
        .filter(|c| c.len() > 1 || c.iter().any(|&n| graph.contains_edge(n, n)))
        .min_by_key(|c| c.iter().map(|n| n.index()).min())?;
    let start = *scc.iter().min_by_key(|n| n.index())?;
    // Breadth-first from start back to start, inside the component.
    let mut parent = vec![None; graph.node_count()];
    let mut queue = VecDeque::from([start]);
    while let Some(n) = queue.pop_front() {
        let mut next: Vec<NodeIndex> = graph.neighbors(n).filter(|m| scc.contains(m)).collect();
        next.sort();
        for m in next {
            if m == start {
                let mut chain = Vec::new();
                let mut at = n;
                while at != start {
                    chain.push(at.index());
                    at = parent[at.index()]?;
                }
                chain.reverse();
                let mut path = vec![start.index()];
                path.extend(chain);
                path.push(start.index());
                return Some(path);
            }
            if parent[m.index()].is_none() {
                parent[m.index()] = Some(n);
                queue.push_back(m);
            }
        }
    }
    None
}

/// Passes that write an export or history resource, and every pass they read data from.
fn live_passes(
    passes: &[Pass],
    resources: &[Declared],
    graph: &DiGraph<usize, Edge>,
    nodes: &[NodeIndex],
) -> Vec<bool> {
    let mut live = vec![false; passes.len()];
    let mut stack: Vec<usize> = passes
        .iter()
        .enumerate()
        .filter(|(_, p)| {
            p.uses.iter().any(|u| {
                let r = &resources[u.resource.0 as usize];
                u.access.writes() && (r.exported || r.role == crate::plan::Role::History)
            })
        })
        .map(|(i, _)| i)
        .collect();
    while let Some(p) = stack.pop() {
        if std::mem::replace(&mut live[p], true) {
            continue;
        }
        for e in graph.edges_directed(nodes[p], Direction::Incoming) {
            if matches!(e.weight(), Edge::Data(_)) {
                stack.push(graph[e.source()]);
            }
        }
    }
    live
}

/// The live passes in demand order: in declaration order, each pass after the passes it
/// waits on, which are placed (the same way, recursively) just before it when not yet placed.
/// A producer declared after its consumer (a subgraph's passes follow the including file's)
/// so runs just before that consumer rather than as early as it could, which would stretch
/// lifetimes; where declaration order is already topological it is kept as is.
fn stable_toposort(graph: &DiGraph<usize, Edge>, nodes: &[NodeIndex], live: &[bool]) -> Vec<usize> {
    let mut placed = vec![false; nodes.len()];
    let mut order = Vec::with_capacity(nodes.len());
    for p in 0..nodes.len() {
        if live[p] {
            place(p, graph, nodes, live, &mut placed, &mut order);
        }
    }
    order
}

/// Places `p` after every pass it waits on (the graph is acyclic: checked before).
fn place(
    p: usize,
    graph: &DiGraph<usize, Edge>,
    nodes: &[NodeIndex],
    live: &[bool],
    placed: &mut [bool],
    order: &mut Vec<usize>,
) {
    if std::mem::replace(&mut placed[p], true) {
        return;
    }
    let mut waits_on: Vec<usize> = graph
        .edges_directed(nodes[p], Direction::Incoming)
        .map(|e| graph[e.source()])
        .filter(|&q| live[q])
        .collect();
    waits_on.sort_unstable();
    waits_on.dedup();
    for q in waits_on {
        place(q, graph, nodes, live, placed, order);
    }
    order.push(p);
}
