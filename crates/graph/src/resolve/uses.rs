//! Recording a pass's access to a resource: one access per resource and pass, unless each
//! names a view and the views share no mip of a layer (a mip chain reads one level and writes
//! the next) or both only read.

use super::context::PassContext;
use crate::flat::{NameRef, ViewDef};
use crate::plan::{Access, Use};

/// The view an access declared, as far as the pass's liveness lets it be evaluated.
pub(crate) enum DeclaredView<'a> {
    /// None written: the access's default.
    None,
    /// Written; evaluated only in live passes (a culled repeat may name a mip that is not).
    Written(&'a ViewDef, bool),
}

impl PassContext<'_> {
    /// Resolves a use, checks it against the resource and records it; false on error.
    pub(crate) fn push_use(
        &mut self,
        uses: &mut Vec<Use>,
        name: &NameRef,
        access: Access,
        view: DeclaredView,
        pass: &str,
    ) -> bool {
        let Some(id) = self.lookup(name, pass) else {
            return false;
        };
        // Views of a culled pass are not evaluated, nor checked for overlap.
        let (view, unchecked) = match view {
            DeclaredView::None => (None, false),
            DeclaredView::Written(def, true) => match self.view(id, def, &access, pass) {
                Some(v) => (Some(v), false),
                None => return false,
            },
            DeclaredView::Written(_, false) => (None, true),
        };
        // An indirect argument buffer may also be read as storage in the same pass.
        let indirect_pair = |a: &Access, b: &Access| {
            matches!(
                (a, b),
                (Access::Indirect, Access::StorageRead) | (Access::StorageRead, Access::Indirect)
            )
        };
        let read_only = |a: &Access| a.reads() && !a.writes();
        // Two views of one texture may share mips when both only read.
        let apart = |u: &Use| match (&u.view, &view) {
            (Some(a), Some(b)) => !a.overlaps(b) || (read_only(&u.access) && read_only(&access)),
            _ => unchecked,
        };
        if let Some(previous) = uses
            .iter()
            .find(|u| u.resource == id && !indirect_pair(&u.access, &access) && !apart(u))
        {
            self.err(
                &name.location,
                format!(
                    "pass `{pass}` uses `{}` twice (first at {}:{}); one access per resource and \
                     pass, unless each names a view and the views share no mip of a layer",
                    name.full, previous.origin.line, previous.origin.column
                ),
            );
            return false;
        }
        if let Some(previous) = uses
            .iter()
            .find(|u| u.local_name == name.local && is_binding(&u.access) && is_binding(&access))
        {
            self.err(
                &name.location,
                format!(
                    "pass `{pass}` binds two accesses to the WGSL global `{}` (first at {}:{}); \
                     give one view its own `binding`",
                    name.local, previous.origin.line, previous.origin.column
                ),
            );
            return false;
        }
        let ok = self.check_access(id, &access, name, pass);
        uses.push(Use {
            resource: id,
            access,
            local_name: name.local.clone(),
            view,
            origin: name.location.clone(),
        });
        ok
    }
}

/// Accesses that take a bind-group entry under their WGSL global's name.
fn is_binding(a: &Access) -> bool {
    matches!(
        a,
        Access::Sampled
            | Access::Filtered
            | Access::StorageRead
            | Access::StorageWrite
            | Access::StorageReadWrite
    )
}
