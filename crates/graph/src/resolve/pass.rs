//! One pass resolved: condition, accesses, uniform blocks, kind, viewport, constants, shader.

use super::constants::{eval_constants, eval_defines};
use super::context::PassContext;
use super::geometry::blend_state;
use super::uses::DeclaredView;
use crate::error::GraphError;
use crate::flat::{DispatchDef, PassDef, PassKindDef, UseKind};
use crate::params::eval;
use crate::plan::{Access, LoadOp, Pass, PassId, ShaderRef, UniformRef, Written};
use crate::schema::{ColorLoad, DepthLoad, DepthWrite};
use std::path::PathBuf;

/// A pass after resolution, enabled or not: the plan's pass, which the compiler marks
/// `cached` once it is scheduled.
#[derive(Debug, Clone)]
pub(crate) struct Resolved {
    pub pass: Pass,
    /// `Some(condition)` when a false `enabled_if` removed it.
    pub disabled_by: Option<String>,
}

fn load_op_color(load: &ColorLoad) -> LoadOp {
    match load {
        ColorLoad::Load => LoadOp::Load,
        ColorLoad::Clear(r, g, b, a) => LoadOp::Clear([*r, *g, *b, *a]),
    }
}

fn load_op_depth(load: &DepthLoad) -> LoadOp {
    match load {
        DepthLoad::Load => LoadOp::Load,
        DepthLoad::Clear(d) => LoadOp::Clear([*d, 0.0, 0.0, 0.0]),
    }
}

impl PassContext<'_> {
    /// Resolves one pass; `None` when it has errors (they are recorded).
    pub(crate) fn pass(&mut self, id: PassId, p: &PassDef) -> Option<Resolved> {
        let name = p.name.value.clone();
        let disabled_by = match &p.enabled_if {
            None => None,
            Some(cond) => match eval(cond, self.params) {
                Ok(v) if v != 0.0 && !v.is_nan() => None,
                Ok(_) => Some(cond.text.clone()),
                Err(e) => {
                    self.errors.push(e);
                    None
                }
            },
        };
        let enabled = disabled_by.is_none();
        let mut uses = Vec::new();
        let mut uniforms = Vec::new();
        let mut ok = true;
        for u in &p.uses {
            if u.kind == UseKind::Uniform {
                if !self.uniforms.contains(u.name.full.as_str()) {
                    self.err(
                        &u.name.location,
                        format!(
                            "pass `{name}` binds unknown uniform block `{}` (declare it in `uniforms`)",
                            u.name.full
                        ),
                    );
                }
                uniforms.push(UniformRef {
                    binding: u.name.local.clone(),
                    block: u.name.full.clone(),
                });
                continue;
            }
            let access = match &u.kind {
                UseKind::Sampled => Access::Sampled,
                UseKind::Filtered => Access::Filtered,
                UseKind::StorageRead => Access::StorageRead,
                UseKind::StorageWrite => Access::StorageWrite,
                UseKind::StorageReadWrite => Access::StorageReadWrite,
                UseKind::Color(load) => Access::Color {
                    load: load_op_color(load),
                    store: false,
                },
                UseKind::Depth(load, write) => Access::Depth {
                    load: load_op_depth(load),
                    write: *write == DepthWrite::ReadWrite,
                    store: false,
                },
                UseKind::Uniform => continue,
            };
            if let UseKind::Depth(DepthLoad::Clear(d), _) = &u.kind {
                if !(0.0..=1.0).contains(d) {
                    self.err(
                        &u.location,
                        format!(
                            "pass `{name}` clears depth `{}` to {d}: expected a value in [0, 1]",
                            u.name.full
                        ),
                    );
                    ok = false;
                }
            }
            let view = match &u.view {
                Some(v) => DeclaredView::Written(v, enabled),
                None => DeclaredView::None,
            };
            ok &= self.push_use(&mut uses, &u.name, access, view, &name);
        }
        let kind = self.kind(p, &mut uses, enabled, &mut ok);
        self.check_kind(p);
        self.check_blend(p, &uses);
        let attachment = self.check_attachment_sizes(p, &uses);
        let viewport = match (&p.viewport, enabled) {
            (Some(r), true) => self.viewport(p, r, attachment),
            _ => None,
        };
        // Only a live pass's values are evaluated (a culled one may not be valid).
        let (constants, defines) = if enabled {
            let constants = eval_constants(&p.constants, self.params, &name);
            let defines = eval_defines(&p.defines, self.params, &name);
            (self.kept(constants, &mut ok), self.kept(defines, &mut ok))
        } else {
            (Vec::new(), Vec::new())
        };

        if let (None, Some((name_at, _))) = (&p.shader, p.defines.first()) {
            self.err(
                &name_at.location,
                format!("pass `{name}` has no shader for its defines to select from"),
            );
            ok = false;
        }
        let shader = match (&p.shader, &p.entry) {
            (Some(path), Some(entry)) => Some(ShaderRef {
                path: PathBuf::from(&path.value),
                entry: entry.value.clone(),
                vertex_entry: p.vertex_entry.as_ref().map(|v| v.value.clone()),
                defines,
            }),
            _ => None,
        };
        if let Some(stage) = p.stage.as_ref().filter(|s| s.value.trim().is_empty()) {
            self.err(
                &stage.location,
                format!("pass `{name}` has an empty `stage` (name one, or leave the field out)"),
            );
        }
        let kind = kind?;
        let pass = Pass {
            id,
            name,
            origin: p.name.location.clone(),
            kind,
            shader,
            uses,
            uniforms,
            blend: match &p.kind {
                PassKindDef::Render { blend, .. } => blend_state(*blend),
                _ => None,
            },
            viewport,
            constants,
            stage: p.stage.as_ref().map(|s| s.value.clone()),
            dispatch_at: dispatch_written(&p.kind),
            cached: false,
        };
        ok.then_some(Resolved { pass, disabled_by })
    }
}

impl PassContext<'_> {
    /// The values, or none with the errors recorded and the pass marked failed.
    fn kept<T>(&mut self, values: Result<Vec<T>, Vec<GraphError>>, ok: &mut bool) -> Vec<T> {
        values.unwrap_or_else(|errors| {
            *ok = false;
            self.errors.extend(errors);
            Vec::new()
        })
    }
}

/// A direct dispatch's three expressions as written.
fn dispatch_written(kind: &PassKindDef) -> Vec<Written> {
    match kind {
        PassKindDef::Compute(DispatchDef::Groups(xyz) | DispatchDef::Threads(xyz)) => xyz
            .iter()
            .map(|e| Written {
                text: e.text.clone(),
                at: e.location.clone(),
            })
            .collect(),
        _ => Vec::new(),
    }
}
