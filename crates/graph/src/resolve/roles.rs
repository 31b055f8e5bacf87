//! Which resources are imported, exported or kept across frames, and the role that follows.

use crate::error::{Errors, GraphError};
use crate::flat::{At, GraphDesc};
use crate::plan::{Location, Role};
use std::collections::{HashMap, HashSet};

/// Which names are imported, exported or kept across frames.
pub(crate) struct Roles {
    imports: HashSet<String>,
    pub exports: HashSet<String>,
}

impl Roles {
    /// The import and export lists, each name checked to be declared and listed once.
    pub fn new(
        desc: &GraphDesc,
        declared: &HashMap<String, Location>,
        errors: &mut Errors,
    ) -> Roles {
        let mut check = |list: &[At<String>], what: &str| {
            let mut out = HashSet::new();
            for name in list {
                if !declared.contains_key(&name.value) {
                    errors.push(GraphError::at(
                        &name.location,
                        format!(
                            "unknown resource `{}` in {what} (declare it in `textures` or `buffers`)",
                            name.value
                        ),
                    ));
                } else if !out.insert(name.value.clone()) {
                    errors.push(GraphError::at(
                        &name.location,
                        format!("`{}` is listed twice in {what}", name.value),
                    ));
                }
            }
            out
        };
        let imports = check(&desc.imports, "imports");
        let exports = check(&desc.exports, "exports");
        Roles { imports, exports }
    }

    /// The role of resource `name`; an imported history resource is an error at `at`.
    pub fn role(&self, name: &str, history: bool, at: &Location, errors: &mut Errors) -> Role {
        let imported = self.imports.contains(name);
        if imported && history {
            errors.push(GraphError::at(
                at,
                format!("`{name}` is imported and so cannot be a history resource"),
            ));
        }
        if imported {
            Role::Import
        } else if history {
            Role::History
        } else if self.exports.contains(name) {
            Role::Export
        } else {
            Role::Transient
        }
    }
}
