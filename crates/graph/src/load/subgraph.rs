//! Including a subgraph: its file read relative to the includer's, nesting and cycles
//! checked, its imports, exports and uniform blocks mapped, its names prefixed, its
//! parameters overridden from the including file's mapping.

use super::scope::{f, join, Names, Scope};
use super::{canonical, Loader, MAX_NESTING};
use crate::error::GraphError;
use crate::flat::ExprAt;
use crate::plan::Location;
use crate::schema::{GraphFile, SubgraphDecl};
use crate::source::{parse_ron, read_text, PathSeg, SourceMap};
use std::collections::BTreeSet;
use std::path::Path;
use std::rc::Rc;

impl Loader {
    /// Includes one subgraph; returns the parameter names its subtree declares.
    pub(super) fn subgraph(
        &mut self,
        sub: &SubgraphDecl,
        path: &[PathSeg],
        s: &Scope,
    ) -> BTreeSet<String> {
        let Some(declared) = self.include(sub, &sub.name, path, s) else {
            return BTreeSet::new();
        };
        for (name, value) in self.param_mapping(sub, &sub.name, path, s, &declared) {
            self.define_param(&name, value, 2 * s.depth);
        }
        declared
    }

    /// Reads, maps and flattens one subgraph (or one copy of a repeated one, its errors
    /// naming the declaration `label`); returns the parameter names its subtree declares, or
    /// none where it could not be read.
    pub(super) fn include(
        &mut self,
        sub: &SubgraphDecl,
        label: &str,
        path: &[PathSeg],
        s: &Scope,
    ) -> Option<BTreeSet<String>> {
        let here = s.at(path);
        let fail = |this: &mut Self, message: String| {
            this.errors.push(GraphError::at(&here, message));
            None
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
        // Each copy of a repeated subgraph (and each light's copy of the same method) reads
        // the same file: parse it once.
        let parsed = match self.parsed.get(&key) {
            Some(parsed) => Rc::clone(parsed),
            None => {
                let src = match read_text(&child_file) {
                    Ok(src) => src,
                    Err(e) => return fail(self, format!("subgraph `{label}`: {}", e.message)),
                };
                let child = match parse_ron::<GraphFile>(&child_file, &src) {
                    Ok(g) => g,
                    Err(e) => {
                        self.errors.push(e);
                        return None;
                    }
                };
                let parsed = Rc::new((child, SourceMap::build(&src)));
                self.parsed.insert(key.clone(), Rc::clone(&parsed));
                parsed
            }
        };
        let (child, map) = (&parsed.0, &parsed.1);
        let names = self.child_names(sub, label, child, path, s);
        let scope = Scope {
            file: &child_file,
            map,
            names,
            depth: s.depth + 1,
            index: Default::default(),
        };
        self.stack.push(key);
        let declared = self.file(child, &scope);
        self.stack.pop();
        Some(declared)
    }

    /// The subgraph's parameter overrides, evaluated in the including file's scope; a name
    /// its subtree does not declare is an error.
    pub(super) fn param_mapping(
        &mut self,
        sub: &SubgraphDecl,
        label: &str,
        path: &[PathSeg],
        s: &Scope,
        declared: &BTreeSet<String>,
    ) -> Vec<(String, ExprAt)> {
        let mut mapped = Vec::new();
        for (name, expr) in &sub.params {
            let at = join(path, &[f("params"), PathSeg::key(name)]);
            if !declared.contains(name) {
                self.errors.push(GraphError::at(
                    &s.at(&at),
                    format!(
                        "subgraph `{label}` ({}) has no parameter `{name}`",
                        sub.file
                    ),
                ));
                continue;
            }
            mapped.push((name.clone(), s.expr(&expr.0, &at)));
        }
        mapped
    }

    /// Checks the import, export and uniform mappings of a subgraph and builds its name
    /// table.
    fn child_names(
        &mut self,
        sub: &SubgraphDecl,
        label: &str,
        child: &GraphFile,
        path: &[PathSeg],
        s: &Scope,
    ) -> Names {
        let mut names = Names {
            prefix: prefix_of(sub, s),
            // The includers' uniform mappings reach every file below them.
            uniforms: s.names.uniforms.clone(),
            ..Names::default()
        };
        let at = |field: &str, key: &str| s.at(&join(path, &[f(field), PathSeg::key(key)]));
        for (import, parent) in &sub.imports {
            let at = at("imports", import);
            if self.mapped(import, &child.imports, IMPORT, &sub.file, &at) {
                names.renames.insert(import.clone(), s.names.full(parent));
                names.import_sites.insert(import.clone(), at);
            }
        }
        for (export, parent) in &sub.exports {
            let at = at("exports", export);
            if self.mapped(export, &child.exports, EXPORT, &sub.file, &at) {
                names.renames.insert(export.clone(), s.names.full(parent));
            }
        }
        for (block, host) in &sub.uniforms {
            let at = at("uniforms", block);
            if self.mapped(block, &child.uniforms, UNIFORM, &sub.file, &at) {
                names.uniforms.insert(block.clone(), s.names.block(host));
            }
        }
        for import in &child.imports {
            if !sub.imports.contains_key(import) {
                self.errors.push(GraphError::at(
                    &s.at(path),
                    format!(
                        "subgraph `{label}` leaves its import `{import}` unmapped (add it to \
                         `imports`)"
                    ),
                ));
            }
        }
        names
    }

    /// Whether a subgraph mapping names one of the child's imports, exports or uniform
    /// blocks (the list `what` names).
    fn mapped(
        &mut self,
        name: &str,
        list: &[String],
        what: (&str, &str),
        file: &str,
        at: &Location,
    ) -> bool {
        let known = list.iter().any(|n| n == name);
        if !known {
            let (noun, verb) = what;
            self.errors.push(GraphError::at(
                at,
                format!(
                    "`{name}` is not {noun} of {file} (it {verb}: {})",
                    list_or_none(list)
                ),
            ));
        }
        known
    }
}

/// What each mapping names, for its error: the noun and the verb of the child's list.
const IMPORT: (&str, &str) = ("an import", "imports");
const EXPORT: (&str, &str) = ("an export", "exports");
const UNIFORM: (&str, &str) = ("a uniform block", "declares");

/// The prefix of a subgraph's names: the includer's and its own name.
pub(super) fn prefix_of(sub: &SubgraphDecl, s: &Scope) -> String {
    format!("{}{}/", s.names.prefix, sub.name)
}

fn list_or_none(names: &[String]) -> String {
    if names.is_empty() {
        "nothing".to_owned()
    } else {
        names.join(", ")
    }
}
