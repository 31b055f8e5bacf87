//! A texture access's view: its mips and layers, evaluated and checked against the texture.

use super::context::PassContext;
use crate::counts::count32;
use crate::flat::{ExprAt, ViewDef};
use crate::plan::{Access, ResourceDesc, ResourceId, Subresource};
use wgpu_types::TextureDimension;

impl PassContext<'_> {
    /// The view `def` of resource `id` for `access`, or `None` after reporting why it is not
    /// one (a buffer, a bound outside the texture, several mips where one is allowed).
    pub(crate) fn view(
        &mut self,
        id: ResourceId,
        def: &ViewDef,
        access: &Access,
        pass: &str,
    ) -> Option<Subresource> {
        let r = &self.resources[id.0 as usize];
        let name = r.name.clone();
        let ResourceDesc::Texture(t) = &r.desc else {
            self.err(
                &def.location,
                format!("pass `{pass}`: `{name}` is a buffer; only textures have mips and layers"),
            );
            return None;
        };
        let (levels, dimension) = (t.mip_level_count, t.dimension);
        let array_layers = match dimension {
            TextureDimension::D3 => 1,
            _ => t.size[2],
        };
        if dimension == TextureDimension::D3 && (def.layer.is_some() || def.layers.is_some()) {
            self.err(
                &def.location,
                format!(
                    "pass `{pass}`: `{name}` is 3D; its slices are not layers (name mips only)"
                ),
            );
            return None;
        }
        // Storage bindings and attachments see one mip; attachments one layer.
        let one_mip = !matches!(access, Access::Sampled | Access::Filtered);
        let one_layer = matches!(access, Access::Color { .. } | Access::Depth { .. });
        let what = |field: &str| format!("view of `{name}` in pass `{pass}`: {field}");
        let base_mip = self.bound(&def.mip, &what("mip"), 0.0, 0)?;
        let base_layer = self.bound(&def.layer, &what("layer"), 0.0, 0)?;
        let default_count = |written: bool, single: bool, total: u32, base: u32| {
            if written || single {
                1
            } else {
                total.saturating_sub(base).max(1)
            }
        };
        let mips = default_count(def.mip.is_some(), one_mip, levels, base_mip);
        let mips = self.bound(&def.mips, &what("mips"), 1.0, mips)?;
        let layers = default_count(def.layer.is_some(), one_layer, array_layers, base_layer);
        let layers = self.bound(&def.layers, &what("layers"), 1.0, layers)?;
        let mut fits = |first: u32, count: u32, total: u32, noun: &str, single: bool| {
            let problem = if u64::from(first) + u64::from(count) > u64::from(total) {
                Some(format!(
                    "{noun}s {first}..{} are past the texture's {total}",
                    u64::from(first) + u64::from(count)
                ))
            } else if single && count != 1 {
                Some(format!(
                    "{} access sees one {noun}, not {count}",
                    access.ron_name()
                ))
            } else {
                None
            };
            if let Some(why) = &problem {
                self.err(
                    &def.location,
                    format!("view of `{name}` in pass `{pass}`: {why}"),
                );
            }
            problem.is_none()
        };
        let ok = fits(base_mip, mips, levels, "mip", one_mip)
            & fits(base_layer, layers, array_layers, "layer", one_layer);
        ok.then_some(Subresource {
            base_mip,
            mips,
            base_layer,
            layers,
        })
    }

    /// A whole number of at least `min`, or `default` when not written.
    fn bound(&mut self, e: &Option<ExprAt>, what: &str, min: f64, default: u32) -> Option<u32> {
        let Some(e) = e else {
            return Some(default);
        };
        count32(e, self.params, what, min)
            .map_err(|error| self.errors.push(error))
            .ok()
    }
}
