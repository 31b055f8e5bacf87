//! The bindings of every pass, rebuilt only for the passes that use an import the host
//! changed, and kept per set of imported resources: a host alternating between a few
//! swapchain images creates no bind group once it has seen each of them.

use crate::bind::{bind_pass, BindContext, BindError, BoundPass};
use crate::pool::{Imported, PoolError};
use crate::prepare::PreparedPass;
use epigraph_graph::plan::{Plan, Role};

/// Bindings kept per pass for distinct sets of imports: a triple-buffered swapchain and one
/// spare.
pub(crate) const KEPT_PER_PASS: usize = 4;

/// Per-pass bindings of the current plan.
#[derive(Debug, Default)]
pub(crate) struct BindCache {
    passes: Vec<PassBinds>,
    created: u64,
}

#[derive(Debug, Default)]
struct PassBinds {
    /// Names of the imports the pass uses, in use order.
    imports: Vec<String>,
    /// Bindings by the imported resources they were built with, the one in use first.
    kept: Vec<(Vec<Imported>, BoundPass)>,
    /// The imports changed since `kept[0]` was chosen (or nothing is bound yet).
    stale: bool,
}

impl BindCache {
    /// Forgets every binding (a new plan or new pipelines) and notes each pass's imports.
    pub(crate) fn reset(&mut self, plan: &Plan) {
        self.passes = plan
            .passes
            .iter()
            .map(|pass| {
                let mut imports: Vec<String> = Vec::new();
                for u in &pass.uses {
                    let r = &plan.resources[u.resource.0 as usize];
                    if r.role == Role::Import && !imports.contains(&r.name) {
                        imports.push(r.name.clone());
                    }
                }
                PassBinds {
                    imports,
                    kept: Vec::new(),
                    stale: true,
                }
            })
            .collect();
    }

    /// Marks the passes using import `name` for rebinding before the next frame.
    pub(crate) fn import_changed(&mut self, name: &str) {
        for pass in &mut self.passes {
            pass.stale |= pass.imports.iter().any(|i| i == name);
        }
    }

    /// Brings every stale pass up to date: bindings kept for its current imports, else new
    /// ones (counted in [`Self::created`]).
    pub(crate) fn ensure(
        &mut self,
        cx: &BindContext,
        prepared: &[PreparedPass],
    ) -> Result<(), BindError> {
        if !self.passes.iter().any(|p| p.stale) {
            return Ok(());
        }
        let scope = cx.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let done = self.rebind_stale(cx, prepared);
        if let Some(e) = crate::error_scope::pop(scope) {
            // Nothing built under an error is kept.
            self.reset(cx.plan);
            return Err(BindError::Wgpu {
                pass: "(frame)".into(),
                message: e.to_string(),
            });
        }
        done
    }

    fn rebind_stale(
        &mut self,
        cx: &BindContext,
        prepared: &[PreparedPass],
    ) -> Result<(), BindError> {
        for (i, pass) in self.passes.iter_mut().enumerate() {
            if !pass.stale {
                continue;
            }
            let key = pass
                .imports
                .iter()
                .map(|name| {
                    cx.pool
                        .imported(name)
                        .cloned()
                        .ok_or_else(|| PoolError::MissingImport { name: name.clone() })
                })
                .collect::<Result<Vec<_>, _>>()?;
            match pass.kept.iter().position(|(k, _)| *k == key) {
                Some(at) => pass.kept[..=at].rotate_right(1),
                None => {
                    let bound = bind_pass(cx, i, &prepared[i])?;
                    self.created += bound.groups.len() as u64;
                    pass.kept.insert(0, (key, bound));
                    pass.kept.truncate(KEPT_PER_PASS);
                }
            }
            pass.stale = false;
        }
        Ok(())
    }

    /// The bindings pass `i` records with; `None` before [`Self::ensure`] bound it.
    pub(crate) fn bound(&self, i: usize) -> Option<&BoundPass> {
        self.passes
            .get(i)
            .filter(|p| !p.stale)
            .and_then(|p| p.kept.first())
            .map(|(_, b)| b)
    }

    /// Bind groups created since the executor was made.
    pub(crate) fn created(&self) -> u64 {
        self.created
    }
}
