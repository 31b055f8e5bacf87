//! Name resolution and static validation: resources get ids, descriptors and roles; passes get
//! typed accesses checked against formats and features.
//!
//! Files by job: [`roles`] (imports, exports, history), [`declare`] (resource descriptors),
//! [`bindings`] (subgraph imports against their parents), [`context`] (what a pass is
//! resolved against), [`pass`] (one pass), [`uses`], [`views`] and [`capabilities`] (accesses, their
//! mips and layers, and what a format allows), [`kind`] (dispatches, draws and copies), [`requirements`] (what each kind
//! of pass must have), [`attachments`] (attachment sizes and viewports), [`constants`].

mod attachments;
mod bindings;
mod capabilities;
pub(crate) mod constants;
mod context;
mod declare;
mod geometry;

pub use geometry::vertex_format_name;
mod kind;
mod pass;
mod requirements;
mod roles;
mod uses;
mod views;

use crate::error::{Errors, GraphError};
use crate::flat::{At, GraphDesc};
use crate::formats::parse_feature;
use crate::limits::Limits;
use crate::plan::GeometryLayout;
use crate::plan::{Features, Location, PassId, ResourceId};
use bindings::check_bindings;
use context::PassContext;
use declare::{buffer, texture};
use roles::Roles;
use std::collections::{BTreeMap, HashMap, HashSet};

pub(crate) use declare::Declared;
pub(crate) use pass::Resolved;

/// Everything resolution produced.
pub(crate) struct Resolution {
    pub features: Features,
    pub geometry: Vec<GeometryLayout>,
    pub resources: Vec<Declared>,
    pub passes: Vec<Resolved>,
}

/// Resolves and validates `desc` under evaluated parameters, collecting every error.
pub(crate) fn resolve(
    desc: &GraphDesc,
    params: &BTreeMap<String, f64>,
    limits: &Limits,
) -> Result<Resolution, Errors> {
    let mut errors = Errors::default();
    let features = features(desc, &mut errors);
    let mut resources = Vec::new();
    let mut index: HashMap<String, ResourceId> = HashMap::new();
    let mut seen: HashMap<String, Location> = HashMap::new();
    let declared_names = desc
        .textures
        .iter()
        .map(|t| &t.name)
        .chain(desc.buffers.iter().map(|b| &b.name));
    for name in declared_names {
        if let Some(first) = seen.get(&name.value) {
            errors.push(duplicate(name, "resource", first));
        } else {
            seen.insert(name.value.clone(), name.location.clone());
        }
    }
    let roles = Roles::new(desc, &seen, &mut errors);
    for t in &desc.textures {
        if let Some(d) = texture(t, params, features, limits, &roles, &mut errors) {
            index
                .entry(d.name.clone())
                .or_insert(ResourceId(resources.len() as u32));
            resources.push(d);
        }
    }
    for b in &desc.buffers {
        if let Some(d) = buffer(b, params, limits, &roles, &mut errors) {
            index
                .entry(d.name.clone())
                .or_insert(ResourceId(resources.len() as u32));
            resources.push(d);
        }
    }
    // Resources that failed to evaluate are still known names, so uses of them are not
    // reported a second time as unknown.
    let failed: HashSet<&str> = seen
        .keys()
        .filter(|n| !index.contains_key(*n))
        .map(String::as_str)
        .collect();
    let uniforms: HashSet<&str> = desc.uniforms.iter().map(|u| u.value.as_str()).collect();
    let (geometry, failed_geometry) = geometry::geometry_layouts(&desc.geometry, &mut errors);
    let mut ctx = PassContext {
        geometry: &geometry,
        failed_geometry: &failed_geometry,
        params,
        features,
        limits,
        resources: &resources,
        index: &index,
        failed: &failed,
        uniforms: &uniforms,
        errors: &mut errors,
    };
    let mut pass_names: HashMap<&str, &Location> = HashMap::new();
    let mut passes = Vec::new();
    for (i, p) in desc.passes.iter().enumerate() {
        if let Some(first) = pass_names.insert(&p.name.value, &p.name.location) {
            ctx.errors.push(duplicate(&p.name, "pass", first));
        }
        if let Some(r) = ctx.pass(PassId(i as u32), p) {
            passes.push(r);
        }
    }
    check_bindings(desc, &resources, &index, &failed, &mut errors);
    errors.into_result(Resolution {
        features,
        geometry,
        resources,
        passes,
    })
}

/// A name declared a second time.
fn duplicate(name: &At<String>, what: &str, first: &Location) -> GraphError {
    GraphError::at(
        &name.location,
        format!(
            "duplicate {what} name `{}` (first declared at {first})",
            name.value
        ),
    )
}

fn features(desc: &GraphDesc, errors: &mut Errors) -> Features {
    let mut all = Features::empty();
    for f in &desc.features {
        match parse_feature(&f.value) {
            Some(feature) => all |= feature,
            None => errors.push(GraphError::at(
                &f.location,
                format!(
                    "unknown feature `{}` (expected a wgpu feature name in snake case, e.g. \
                     `float32_filterable`)",
                    f.value
                ),
            )),
        }
    }
    all
}
