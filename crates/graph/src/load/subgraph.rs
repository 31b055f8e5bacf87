//! Including a subgraph: its file read relative to the includer's, nesting and cycles
//! checked, its imports and exports mapped, its names prefixed, its parameters overridden
//! from the including file's mapping.

use super::scope::{f, join, Names, Scope};
use super::{canonical, Loader, MAX_NESTING};
use crate::error::GraphError;
use crate::plan::Location;
use crate::schema::{GraphFile, SubgraphDecl};
use crate::source::{parse_ron, read_text, PathSeg, SourceMap};
use std::collections::BTreeSet;
use std::path::Path;

impl Loader {
    /// Includes one subgraph; returns the parameter names its subtree declares.
    pub(super) fn subgraph(
        &mut self,
        sub: &SubgraphDecl,
        path: &[PathSeg],
        s: &Scope,
    ) -> BTreeSet<String> {
        let here = s.at(path);
        let fail = |this: &mut Self, message: String| {
            this.errors.push(GraphError::at(&here, message));
            BTreeSet::new()
        };
        if sub.name.is_empty() || sub.name.contains('/') {
            return fail(
                self,
                format!(
                    "subgraph name `{}` must be non-empty and contain no `/`",
                    sub.name
                ),
            );
        }
        if s.depth + 1 > MAX_NESTING {
            return fail(
                self,
                format!("subgraphs nested deeper than {MAX_NESTING} levels"),
            );
        }
        let child_file = s
            .file
            .parent()
            .unwrap_or_else(|| Path::new(""))
            .join(&sub.file);
        let key = canonical(&child_file);
        if let Some(start) = self.stack.iter().position(|p| *p == key) {
            let chain: Vec<String> = self.stack[start..]
                .iter()
                .chain(std::iter::once(&key))
                .map(|p| p.display().to_string())
                .collect();
            return fail(
                self,
                format!("subgraph includes itself: {}", chain.join(" -> ")),
            );
        }
        let src = match read_text(&child_file) {
            Ok(src) => src,
            Err(e) => return fail(self, format!("subgraph `{}`: {}", sub.name, e.message)),
        };
        let child = match parse_ron::<GraphFile>(&child_file, &src) {
            Ok(g) => g,
            Err(e) => {
                self.errors.push(e);
                return BTreeSet::new();
            }
        };
        let names = self.child_names(sub, &child, path, s);
        let map = SourceMap::build(&src);
        let scope = Scope {
            file: &child_file,
            map: &map,
            names,
            depth: s.depth + 1,
            index: Default::default(),
        };
        self.stack.push(key);
        let declared = self.file(&child, &scope);
        self.stack.pop();
        for (name, expr) in &sub.params {
            let at = join(path, &[f("params"), PathSeg::key(name)]);
            if !declared.contains(name) {
                self.errors.push(GraphError::at(
                    &s.at(&at),
                    format!(
                        "subgraph `{}` ({}) has no parameter `{name}`",
                        sub.name, sub.file
                    ),
                ));
                continue;
            }
            self.define_param(name, s.expr(&expr.0, &at), 2 * s.depth);
        }
        declared
    }

    /// Checks the import and export mappings of a subgraph and builds its name table.
    fn child_names(
        &mut self,
        sub: &SubgraphDecl,
        child: &GraphFile,
        path: &[PathSeg],
        s: &Scope,
    ) -> Names {
        let mut names = Names {
            prefix: format!("{}{}/", s.names.prefix, sub.name),
            ..Names::default()
        };
        for (import, parent) in &sub.imports {
            let at = s.at(&join(path, &[f("imports"), PathSeg::key(import)]));
            if self.mapped(import, &child.imports, "import", &sub.file, &at) {
                names.renames.insert(import.clone(), s.names.full(parent));
                names.import_sites.insert(import.clone(), at);
            }
        }
        for (export, parent) in &sub.exports {
            let at = s.at(&join(path, &[f("exports"), PathSeg::key(export)]));
            if self.mapped(export, &child.exports, "export", &sub.file, &at) {
                names.renames.insert(export.clone(), s.names.full(parent));
            }
        }
        for import in &child.imports {
            if !sub.imports.contains_key(import) {
                self.errors.push(GraphError::at(
                    &s.at(path),
                    format!(
                        "subgraph `{}` leaves its import `{import}` unmapped (add it to `imports`)",
                        sub.name
                    ),
                ));
            }
        }
        names
    }

    /// Whether a subgraph mapping names one of the child's imports or exports (`what`).
    fn mapped(
        &mut self,
        name: &str,
        list: &[String],
        what: &str,
        file: &str,
        at: &Location,
    ) -> bool {
        let known = list.iter().any(|n| n == name);
        if !known {
            self.errors.push(GraphError::at(
                at,
                format!(
                    "`{name}` is not an {what} of {file} (it {what}s: {})",
                    list_or_none(list)
                ),
            ));
        }
        known
    }
}

fn list_or_none(names: &[String]) -> String {
    if names.is_empty() {
        "nothing".to_owned()
    } else {
        names.join(", ")
    }
}
