//! The local parameters of one copy of a repeated subgraph: the names its `params` maps, and
//! every parameter of its subtree whose default reads a local one, directly or through
//! others. They take the copy's prefix (`light_3/point_light`) in every expression of the
//! copy; every other parameter stays shared with the rest of the graph.

use super::exprs::each_expr;
use super::Loader;
use crate::flat::{ExprAt, GraphDesc, ParamDef};
use crate::names::{referenced, rename};
use std::collections::{BTreeMap, BTreeSet, HashMap};

impl Loader {
    /// Merges a copy flattened on its own (`part`, with the ranks of its parameters) into
    /// the description, its local parameters renamed `prefix` + name; `mapped`, the copy's
    /// `params` evaluated in the includer's scope, defines them over every default.
    pub(super) fn merge_copy(
        &mut self,
        mut part: GraphDesc,
        ranks: &HashMap<String, usize>,
        mapped: Vec<(String, ExprAt)>,
        prefix: &str,
    ) {
        let local = local_names(&part.params, &mapped, prefix);
        let renamed = |name: &str| local.contains(name).then(|| format!("{prefix}{name}"));
        each_expr(&mut part, &mut |e| e.text = rename(&e.text, renamed));
        for name in &local {
            // A range holds for each copy; an includer's comes first, as for any parameter.
            let range = self.out.ranges.get(name).or(part.ranges.get(name)).cloned();
            if let Some(range) = range {
                self.out
                    .ranges
                    .entry(format!("{prefix}{name}"))
                    .or_insert(range);
            }
        }
        for (name, range) in part.ranges {
            if local.contains(&name) {
                self.carried_ranges.insert(name.clone());
            }
            self.out.ranges.entry(name).or_insert(range);
        }
        for (name, def) in part.params {
            let rank = ranks.get(&name).copied().unwrap_or(usize::MAX);
            let name = renamed(&name).unwrap_or(name);
            self.define_param(&name, def.value, rank);
        }
        // The strongest rank: the mapping wins over every default of the copy.
        for (name, value) in mapped {
            self.define_param(&format!("{prefix}{name}"), value, 0);
        }
        let out = &mut self.out;
        out.features.extend(part.features);
        out.uniforms.extend(part.uniforms);
        out.geometry.extend(part.geometry);
        out.textures.extend(part.textures);
        out.buffers.extend(part.buffers);
        out.passes.extend(part.passes);
        out.bindings.extend(part.bindings);
    }

    /// Drops the ranges that came with parameters the copies made local, where no file
    /// declares the parameter itself (their copies keep them under their own names).
    pub(super) fn drop_carried_ranges(&mut self) {
        let GraphDesc { params, ranges, .. } = &mut self.out;
        let carried = &self.carried_ranges;
        ranges.retain(|name, _| !carried.contains(name) || params.contains_key(name));
    }
}

/// The mapped names and every parameter whose default reads a local one, to a fixed point;
/// the locals of copies nested in this one (already `prefix`ed) are theirs.
fn local_names(
    params: &BTreeMap<String, ParamDef>,
    mapped: &[(String, ExprAt)],
    prefix: &str,
) -> BTreeSet<String> {
    let mut local: BTreeSet<String> = mapped.iter().map(|(name, _)| name.clone()).collect();
    loop {
        let reads_local = |def: &ParamDef| referenced(&def.value.text).any(|n| local.contains(n));
        let more: Vec<String> = params
            .iter()
            .filter(|(name, def)| {
                !local.contains(*name) && !name.starts_with(prefix) && reads_local(def)
            })
            .map(|(name, _)| name.clone())
            .collect();
        if more.is_empty() {
            return local;
        }
        local.extend(more);
    }
}
