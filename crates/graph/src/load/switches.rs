//! Switches and selectors need declared ranges: a parameter that an `enabled_if` or a shader
//! define reads as true or false, or compares with a number, picks passes and permutations,
//! and without a range `use_trees: 3.5` or `method: 1e9` would pick some of them silently.

use super::Loader;
use crate::error::GraphError;
use crate::expr::{Ast, SwitchUse};
use std::collections::BTreeSet;

impl Loader {
    /// One error per parameter (at its first such use) that the flattened graph uses as a
    /// switch or selector in a condition without declaring its range. Parameters the graph
    /// does not declare, and conditions that do not parse, are the compiler's to report.
    pub(super) fn switch_ranges(&mut self) {
        let mut reported = BTreeSet::new();
        for pass in &self.out.passes {
            let conditions = pass
                .enabled_if
                .iter()
                .map(|e| ("`enabled_if`".to_owned(), e))
                .chain(
                    pass.defines
                        .iter()
                        .map(|(name, e)| (format!("the define `{}`", name.value), e)),
                );
            for (what, e) in conditions {
                let Ok(ast) = Ast::parse(&e.text) else {
                    continue;
                };
                for (name, offset, usage) in ast.switch_uses() {
                    let declared = self.out.params.contains_key(name);
                    if !declared || self.out.ranges.contains_key(name) {
                        continue;
                    }
                    if !reported.insert(name.to_owned()) {
                        continue;
                    }
                    // A copy's local parameter takes its range from the child's own name.
                    let bare = name.rsplit('/').next().unwrap_or(name);
                    let (how, max) = match usage {
                        SwitchUse::Switch => ("as a switch", "1"),
                        SwitchUse::Selector => ("as a selector", "its largest value"),
                    };
                    self.errors.push(GraphError::at(
                        &e.location_at(offset),
                        format!(
                            "parameter `{name}` is used {how} in {what} of pass `{}` but \
                             declares no range (add `\"{bare}\": (min: 0, max: {max}, integer: \
                             true)` to `ranges`)",
                            pass.name.value
                        ),
                    ));
                }
            }
        }
    }
}
