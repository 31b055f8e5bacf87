//! The device limits only a reflected shader decides: a `Threads` dispatch's workgroup count
//! (its workgroup size is the shader's) and a uniform block's binding size.

use crate::error::LoadError;
use crate::reflect::{BindingKind, ReflectedBinding};
use epigraph_graph::plan::{Dispatch, Pass, PassKind};
use std::path::Path;

/// Every axis of a `Threads` dispatch whose workgroups, at the shader's `workgroup_size`,
/// exceed `max_compute_workgroups_per_dimension`; reported at the dispatch expression.
pub fn check_dispatch(
    pass: &Pass,
    workgroup_size: [u32; 3],
    limits: &wgpu::Limits,
) -> Vec<LoadError> {
    let PassKind::Compute(Dispatch::Threads(threads)) = pass.kind else {
        return Vec::new();
    };
    let max = limits.max_compute_workgroups_per_dimension;
    let mut errors = Vec::new();
    for (axis, name) in ["x", "y", "z"].iter().enumerate() {
        let size = workgroup_size[axis].max(1);
        let groups = threads[axis].div_ceil(size);
        if groups <= max {
            continue;
        }
        // The compiler records the three expressions of every direct dispatch.
        let (text, origin) = pass.dispatch_at.get(axis).map_or_else(
            || (String::new(), pass.origin.clone()),
            |w| (format!(" `{}`", w.text), w.at.clone()),
        );
        errors.push(LoadError::Limit {
            origin,
            pass: pass.name.clone(),
            message: format!(
                "dispatch {name}{text} gives {} threads, {groups} workgroups of the shader's \
                 {size} (@workgroup_size {name}): over the device's \
                 max_compute_workgroups_per_dimension {max}",
                threads[axis]
            ),
        });
    }
    errors
}

/// A uniform block larger than one binding may be: `max_uniform_buffer_binding_size`, or the
/// storage limit where uniform blocks are bound as read-only storage.
pub fn check_uniform(
    pass: &Pass,
    shader: &Path,
    binding: &ReflectedBinding,
    as_storage: bool,
    limits: &wgpu::Limits,
) -> Option<LoadError> {
    let BindingKind::Uniform { size } = binding.kind else {
        return None;
    };
    let (max, limit, note) = if as_storage {
        (
            limits.max_storage_buffer_binding_size,
            "max_storage_buffer_binding_size",
            " (this device binds uniform blocks as read-only storage)",
        )
    } else {
        (
            limits.max_uniform_buffer_binding_size,
            "max_uniform_buffer_binding_size",
            "",
        )
    };
    (size > max).then(|| LoadError::Limit {
        origin: pass.origin.clone(),
        pass: pass.name.clone(),
        message: format!(
            "shader `{}`: uniform `{}` ({}:{}) is {size} bytes: over the device's {limit} {max}{note}",
            shader.display(),
            binding.name,
            binding.declared_at.0.display(),
            binding.declared_at.1
        ),
    })
}
