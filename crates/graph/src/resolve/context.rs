//! What every pass is resolved against: parameters, features, the declared resources and
//! uniform blocks, and the error list.

use super::declare::Declared;
use crate::error::{Errors, GraphError};
use crate::flat::NameRef;
use crate::limits::Limits;
use crate::plan::{Features, GeometryLayout, Location, ResourceId};
use std::collections::{BTreeMap, HashMap, HashSet};

/// The resolved resources and names a pass may refer to.
pub(crate) struct PassContext<'a> {
    pub params: &'a BTreeMap<String, f64>,
    pub features: Features,
    pub limits: &'a Limits,
    pub resources: &'a [Declared],
    pub index: &'a HashMap<String, ResourceId>,
    pub failed: &'a HashSet<&'a str>,
    pub uniforms: &'a HashSet<&'a str>,
    pub geometry: &'a [GeometryLayout],
    pub failed_geometry: &'a [String],
    pub errors: &'a mut Errors,
}

impl PassContext<'_> {
    /// Records an error at `at`.
    pub fn err(&mut self, at: &Location, message: String) {
        self.errors.push(GraphError::at(at, message));
    }

    /// The id of a resource a pass names; an unknown name is an error (once).
    pub fn lookup(&mut self, name: &NameRef, pass: &str) -> Option<ResourceId> {
        if let Some(id) = self.index.get(&name.full) {
            return Some(*id);
        }
        if !self.failed.contains(name.full.as_str()) {
            self.err(
                &name.location,
                format!(
                    "pass `{pass}` uses unknown resource `{}` (declare it in `textures` or `buffers`)",
                    name.full
                ),
            );
        }
        None
    }
}
