//! Recording a pass's access to a resource: one access per resource and pass.

use super::context::PassContext;
use crate::flat::NameRef;
use crate::plan::{Access, Use};

impl PassContext<'_> {
    /// Resolves a use, checks it against the resource and records it; false on error.
    pub(crate) fn push_use(
        &mut self,
        uses: &mut Vec<Use>,
        name: &NameRef,
        access: Access,
        pass: &str,
    ) -> bool {
        let Some(id) = self.lookup(name, pass) else {
            return false;
        };
        // An indirect argument buffer may also be read as storage in the same pass.
        let compatible = |a: &Access, b: &Access| {
            matches!(
                (a, b),
                (Access::Indirect, Access::StorageRead) | (Access::StorageRead, Access::Indirect)
            )
        };
        if let Some(previous) = uses
            .iter()
            .find(|u| u.resource == id && !compatible(&u.access, &access))
        {
            self.err(
                &name.location,
                format!(
                    "pass `{pass}` uses `{}` twice (first at {}:{}); one access per resource and pass",
                    name.full, previous.origin.line, previous.origin.column
                ),
            );
            return false;
        }
        let ok = self.check_access(id, &access, name, pass);
        uses.push(Use {
            resource: id,
            access,
            local_name: name.local.clone(),
            origin: name.location.clone(),
        });
        ok
    }
}
