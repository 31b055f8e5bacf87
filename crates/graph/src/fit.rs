//! A placed plan against the device's limits: storage bindings, the buffer arena and the
//! allocation budget, each reported where the bytes were declared.

use crate::error::{Errors, GraphError};
use crate::limits::Limits;
use crate::plan::{Arena, BufferUsages, MemoryReport, Placement, Resource, ResourceDesc};
use crate::resolve::Declared;

/// Every figure of a placed plan over `limits`; `declared` is indexed like `resources`.
pub(crate) fn check_fit(
    resources: &[Resource],
    declared: &[Declared],
    arena: &Arena,
    memory: &MemoryReport,
    limits: &Limits,
) -> Result<(), Errors> {
    let mut errors = Errors::default();
    let max = limits.max_storage_buffer_binding_size;
    for (r, d) in resources.iter().zip(declared) {
        let ResourceDesc::Buffer(b) = &r.desc else {
            continue;
        };
        if b.usage.contains(BufferUsages::STORAGE) && b.size > max {
            errors.push(GraphError::at(
                &d.size_at,
                format!(
                    "`{}` is {} bytes and bound as storage: over the device's \
                     max_storage_buffer_binding_size {max}",
                    r.name, b.size
                ),
            ));
        }
    }
    let in_arena = |r: &&Resource| matches!(r.placement, Placement::Arena(_));
    if arena.size > limits.max_buffer_size {
        if let Some(r) = largest(resources, in_arena) {
            errors.push(GraphError::at(
                &declared[r.id.0 as usize].size_at,
                format!(
                    "the buffer arena is {} bytes, over the device's max_buffer_size {}; its \
                     largest resident is `{}` ({} bytes)",
                    arena.size, limits.max_buffer_size, r.name, r.bytes
                ),
            ));
        }
    }
    if let Some(budget) = limits.budget_bytes {
        let allocated =
            |r: &&Resource| matches!(r.placement, Placement::Arena(_) | Placement::TextureSlot(_));
        if memory.allocated_bytes > budget {
            if let Some(r) = largest(resources, allocated) {
                errors.push(GraphError::at(
                    &declared[r.id.0 as usize].size_at,
                    format!(
                        "the plan allocates {} bytes, over the budget of {budget}; its largest \
                         resource is `{}` ({} bytes)",
                        memory.allocated_bytes, r.name, r.bytes
                    ),
                ));
            }
        }
    }
    errors.into_result(())
}

/// The resource of most bytes among those `keep` selects (the first of equals).
fn largest<'a>(
    resources: &'a [Resource],
    keep: impl Fn(&&'a Resource) -> bool,
) -> Option<&'a Resource> {
    resources
        .iter()
        .filter(keep)
        .fold(None, |best: Option<&Resource>, r| match best {
            Some(b) if b.bytes >= r.bytes => Some(b),
            _ => Some(r),
        })
}
