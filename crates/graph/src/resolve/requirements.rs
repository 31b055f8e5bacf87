//! What each kind of pass must have: a WGSL shader and entry point unless it copies,
//! attachments exactly when it draws, a vertex entry for a general draw.

use super::context::PassContext;
use crate::flat::{PassDef, PassKindDef, UseKind};

impl PassContext<'_> {
    /// Records an error for each thing the pass's kind needs and lacks, or has and must not.
    pub(crate) fn check_kind(&mut self, p: &PassDef) {
        let pass = &p.name.value;
        // Counted as declared, so an unknown attachment name is reported once.
        let attachments = p
            .uses
            .iter()
            .filter(|u| matches!(u.kind, UseKind::Color(_) | UseKind::Depth(..)))
            .count();
        let needs_shader = !matches!(p.kind, PassKindDef::Copy { .. });
        if needs_shader {
            if p.shader.is_none() {
                self.err(
                    &p.name.location,
                    format!("pass `{pass}` needs a `shader` (a WGSL file)"),
                );
            }
            if p.entry.is_none() {
                self.err(
                    &p.name.location,
                    format!("pass `{pass}` needs an `entry` point"),
                );
            }
        } else if let Some(s) = &p.shader {
            self.err(
                &s.location,
                format!("pass `{pass}` is a Copy: it has no shader"),
            );
        }
        if let Some(s) = &p.shader {
            if !s.value.ends_with(".wgsl") {
                self.err(
                    &s.location,
                    format!(
                        "shader `{}` of pass `{pass}`: expected a .wgsl file",
                        s.value
                    ),
                );
            }
        }
        match &p.kind {
            PassKindDef::Compute(_) if attachments > 0 => self.err(
                &p.name.location,
                format!(
                    "pass `{pass}` is a compute pass: it cannot have Color or Depth attachments"
                ),
            ),
            PassKindDef::Fullscreen | PassKindDef::Render { .. } | PassKindDef::Draw(_)
                if attachments == 0 =>
            {
                self.err(
                    &p.name.location,
                    format!("pass `{pass}` draws: it needs at least one Color or Depth attachment"),
                )
            }
            PassKindDef::Render { .. } | PassKindDef::Draw(_) if p.vertex_entry.is_none() => self
                .err(
                    &p.name.location,
                    format!("pass `{pass}` draws with a vertex shader: it needs a `vertex_entry`"),
                ),
            _ => {}
        }
    }
}
