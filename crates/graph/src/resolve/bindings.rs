//! Subgraph imports checked against the parent resources that feed them.

use super::declare::Declared;
use crate::error::{Errors, GraphError};
use crate::flat::GraphDesc;
use crate::formats::{format_name, parse_format};
use crate::plan::{ResourceDesc, ResourceId};
use std::collections::{HashMap, HashSet};

/// Subgraph imports must be fed a resource of the format the subgraph declares.
pub(crate) fn check_bindings(
    desc: &GraphDesc,
    resources: &[Declared],
    index: &HashMap<String, ResourceId>,
    failed: &HashSet<&str>,
    errors: &mut Errors,
) {
    for b in &desc.bindings {
        if failed.contains(b.parent.as_str()) {
            // Its own error was reported where it was declared.
            continue;
        }
        let Some(id) = index.get(&b.parent) else {
            errors.push(GraphError::at(
                &b.location,
                format!(
                    "import `{}` is mapped to `{}`, which is not a resource of the including graph",
                    b.import, b.parent
                ),
            ));
            continue;
        };
        let actual = &resources[id.0 as usize].desc;
        match (&b.expected_format, actual) {
            (Some(expected), ResourceDesc::Texture(t)) => {
                if parse_format(&expected.value) != Some(t.format) {
                    errors.push(GraphError::at(
                        &b.location,
                        format!(
                            "import `{}` expects format `{}` (declared at {}), but `{}` is `{}`",
                            b.import,
                            expected.value,
                            expected.location,
                            b.parent,
                            format_name(t.format)
                        ),
                    ));
                }
            }
            (Some(_), ResourceDesc::Buffer(_)) => errors.push(GraphError::at(
                &b.location,
                format!(
                    "import `{}` is a texture, but `{}` is a buffer",
                    b.import, b.parent
                ),
            )),
            (None, ResourceDesc::Texture(_)) => errors.push(GraphError::at(
                &b.location,
                format!(
                    "import `{}` is a buffer, but `{}` is a texture",
                    b.import, b.parent
                ),
            )),
            (None, ResourceDesc::Buffer(_)) => {}
        }
    }
}
