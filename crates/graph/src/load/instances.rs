//! Repeated subgraphs (`repeat` on a subgraph declaration): the file included once per index
//! value, `{index}` written into each copy's name and into the values of its `imports`,
//! `exports` and `uniforms`, the index bound as a number in its `params` expressions. Each
//! copy is flattened on its own, so that `local` can give its parameters the copy's prefix.

use super::scope::{f, join, Scope};
use super::subgraph::prefix_of;
use super::{empty, Loader};
use crate::error::GraphError;
use crate::schema::{RepeatDecl, SubgraphDecl};
use crate::source::PathSeg;
use std::collections::{BTreeMap, BTreeSet};

impl Loader {
    /// Includes every copy of a repeated subgraph; returns the parameter names its subtree
    /// declares.
    pub(super) fn instances(
        &mut self,
        sub: &SubgraphDecl,
        repeat: &RepeatDecl,
        path: &[PathSeg],
        s: &Scope,
    ) -> BTreeSet<String> {
        let at = s.at(&join(path, &[f("repeat")]));
        let Some(values) = self.repeat_values(repeat, &at) else {
            return BTreeSet::new();
        };
        let token = format!("{{{}}}", repeat.index);
        if !sub.name.contains(&token) {
            self.errors.push(GraphError::at(
                &s.at(&join(path, &[f("name")])),
                format!(
                    "subgraph `{}` repeats over `{}`: its name must hold `{token}` so that each \
                     copy has a prefix of its own",
                    sub.name, repeat.index
                ),
            ));
            return BTreeSet::new();
        }
        let first_error = self.errors.0.len();
        let mut declared = BTreeSet::new();
        for value in values {
            *s.index.borrow_mut() = Some((repeat.index.clone(), value));
            declared.extend(self.copy(&instance(sub, &token, value), &sub.name, path, s));
        }
        *s.index.borrow_mut() = None;
        // The copies repeat their files' errors word for word: each is reported once.
        for e in self.errors.0.split_off(first_error) {
            if !self.errors.0[first_error..].contains(&e) {
                self.errors.push(e);
            }
        }
        declared
    }

    /// Includes one copy of the declaration `label`, flattened apart from the rest and then
    /// merged into it.
    fn copy(
        &mut self,
        sub: &SubgraphDecl,
        label: &str,
        path: &[PathSeg],
        s: &Scope,
    ) -> BTreeSet<String> {
        let rest = std::mem::replace(&mut self.out, empty(s.file));
        let rest_ranks = std::mem::take(&mut self.ranks);
        let declared = self.include(sub, label, path, s);
        let mapped = match &declared {
            Some(names) => self.param_mapping(sub, label, path, s, names),
            None => Vec::new(),
        };
        let part = std::mem::replace(&mut self.out, rest);
        let ranks = std::mem::replace(&mut self.ranks, rest_ranks);
        self.merge_copy(part, &ranks, mapped, &prefix_of(sub, s));
        declared.unwrap_or_default()
    }
}

/// The declaration of copy `value`: `token` written as the value in its name and mappings.
fn instance(sub: &SubgraphDecl, token: &str, value: i64) -> SubgraphDecl {
    let put = |text: &str| text.replace(token, &value.to_string());
    let values = |map: &BTreeMap<String, String>| -> BTreeMap<String, String> {
        map.iter().map(|(k, v)| (k.clone(), put(v))).collect()
    };
    SubgraphDecl {
        name: put(&sub.name),
        file: sub.file.clone(),
        params: sub.params.clone(),
        imports: values(&sub.imports),
        exports: values(&sub.exports),
        uniforms: values(&sub.uniforms),
        repeat: None,
    }
}
