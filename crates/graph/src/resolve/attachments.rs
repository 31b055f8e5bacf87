//! A pass's attachments share one size (their mips'), and a draw's viewport lies inside it.

use super::context::PassContext;
use crate::flat::{PassDef, PassKindDef, RectDef};
use crate::plan::{Access, Rect, ResourceDesc, Use};
use crate::rects::{eval_rect, outside};

impl PassContext<'_> {
    /// Checks that the attachments share one size; returns the first one's name and size.
    pub(crate) fn check_attachment_sizes(
        &mut self,
        p: &PassDef,
        uses: &[Use],
    ) -> Option<(String, [u32; 2])> {
        let mut first: Option<(&str, [u32; 2])> = None;
        for u in uses {
            if !matches!(u.access, Access::Color { .. } | Access::Depth { .. }) {
                continue;
            }
            let r = &self.resources[u.resource.0 as usize];
            let ResourceDesc::Texture(t) = &r.desc else {
                continue;
            };
            // An attachment's size is its mip's.
            let mip = u.view.map_or(0, |v| v.base_mip);
            let size = [(t.size[0] >> mip).max(1), (t.size[1] >> mip).max(1)];
            match first {
                None => first = Some((&r.name, size)),
                Some((other, s)) if s != size => {
                    let message = format!(
                        "pass `{}`: attachment `{}` is {}x{} but `{other}` is {}x{}; attachments \
                         of a pass must have one size",
                        p.name.value, r.name, size[0], size[1], s[0], s[1]
                    );
                    self.err(&u.origin, message);
                }
                _ => {}
            }
        }
        first.map(|(name, size)| (name.to_owned(), size))
    }

    /// A draw's viewport, evaluated and checked against its attachments' size.
    pub(crate) fn viewport(
        &mut self,
        p: &PassDef,
        r: &RectDef,
        attachment: Option<(String, [u32; 2])>,
    ) -> Option<Rect> {
        let pass = &p.name.value;
        if !matches!(
            p.kind,
            PassKindDef::Fullscreen | PassKindDef::Render { .. } | PassKindDef::Draw(_)
        ) {
            self.err(
                &r.location,
                format!("pass `{pass}` does not draw: a viewport applies to Fullscreen, Render and Draw passes"),
            );
            return None;
        }
        let rect = eval_rect(r, self.params, &format!("viewport of pass `{pass}`"))
            .map_err(|errors| self.errors.extend(errors))
            .ok()?;
        let (name, size) = attachment?;
        if let Some(why) = outside(rect, size) {
            self.err(
                &r.location,
                format!("viewport of pass `{pass}` on attachment `{name}`: {why}"),
            );
        }
        Some(rect)
    }
}
