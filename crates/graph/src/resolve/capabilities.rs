//! What a resource's kind and format allow: texture binding, filtering, storage modes,
//! attachments, blending, indirect arguments, under the declared features.

use super::context::PassContext;
use crate::flat::{NameRef, PassDef, PassKindDef};
use crate::formats::format_name;
use crate::plan::{
    Access, Features, ResourceDesc, ResourceId, TextureDimension, TextureFormat, TextureUsages, Use,
};
use crate::schema::Blend;
use wgpu_types::TextureFormatFeatureFlags;

impl PassContext<'_> {
    /// Whether `access` suits the resource `id`; an error is recorded where it does not.
    pub(crate) fn check_access(
        &mut self,
        id: ResourceId,
        access: &Access,
        name: &NameRef,
        pass: &str,
    ) -> bool {
        let r = &self.resources[id.0 as usize];
        let what = access.ron_name();
        let texture = match &r.desc {
            ResourceDesc::Texture(t) => t,
            ResourceDesc::Buffer(_) => {
                let buffer_ok = matches!(
                    access,
                    Access::StorageRead
                        | Access::StorageWrite
                        | Access::StorageReadWrite
                        | Access::Indirect
                        | Access::CopySrc
                        | Access::CopyDst
                        | Access::CopyDstRegion
                );
                if !buffer_ok {
                    self.err(
                        &name.location,
                        format!(
                            "pass `{pass}`: `{}` is a buffer; {what} needs a texture",
                            r.name
                        ),
                    );
                }
                return buffer_ok;
            }
        };
        let f = texture.format;
        let ff = f.guaranteed_format_features(self.features);
        let fail = |this: &mut Self, why: String| {
            this.err(
                &name.location,
                format!(
                    "pass `{pass}`: {what} access to `{}` ({}): {why}",
                    r.name,
                    format_name(f)
                ),
            );
            false
        };
        let storage = |flag: TextureFormatFeatureFlags, mode: &str| {
            if f.is_depth_stencil_format() {
                Some("a depth format cannot be a storage texture".to_owned())
            } else if !ff.allowed_usages.contains(TextureUsages::STORAGE_BINDING)
                || !ff.flags.contains(flag)
            {
                Some(format!(
                    "the format has no {mode} storage binding under the declared features"
                ))
            } else {
                None
            }
        };
        let problem = match access {
            Access::Indirect => Some("indirect arguments must be a buffer".to_owned()),
            Access::Sampled => (!ff.allowed_usages.contains(TextureUsages::TEXTURE_BINDING))
                .then(|| "the format cannot be bound as a texture".to_owned()),
            Access::Filtered => filter_problem(f, self.features, ff.flags),
            Access::StorageRead => {
                storage(TextureFormatFeatureFlags::STORAGE_READ_ONLY, "read-only")
            }
            Access::StorageWrite => {
                storage(TextureFormatFeatureFlags::STORAGE_WRITE_ONLY, "write-only")
            }
            Access::StorageReadWrite => storage(
                TextureFormatFeatureFlags::STORAGE_READ_WRITE,
                "read-write (only r32float, r32uint and r32sint have one)",
            ),
            Access::Color { .. } => {
                if f.has_depth_aspect() || f.has_stencil_aspect() {
                    Some("a colour attachment needs a colour format; use Depth".to_owned())
                } else if !ff.allowed_usages.contains(TextureUsages::RENDER_ATTACHMENT) {
                    Some("the format cannot be a render attachment".to_owned())
                } else if texture.dimension != TextureDimension::D2 {
                    Some("attachments must be 2D".to_owned())
                } else {
                    None
                }
            }
            Access::Depth { .. } => (!f.has_depth_aspect()).then(|| {
                "a depth attachment needs a depth format (depth16unorm, depth24plus, \
                 depth24plus-stencil8, depth32float or depth32float-stencil8)"
                    .to_owned()
            }),
            Access::CopySrc | Access::CopyDst | Access::CopyDstRegion => None,
        };
        match problem {
            Some(why) => fail(self, why),
            None => true,
        }
    }
}

impl PassContext<'_> {
    /// A blending draw's colour targets must be blendable under the declared features (wgpu
    /// refuses the pipeline otherwise); an error at each attachment that is not.
    pub(crate) fn check_blend(&mut self, p: &PassDef, uses: &[Use]) {
        let blend = match &p.kind {
            PassKindDef::Render { blend, .. } => *blend,
            PassKindDef::Draw(draw) => draw.blend,
            _ => return,
        };
        if blend == Blend::Replace {
            return;
        }
        let blendable = |f: TextureFormat, features: Features| {
            let ff = f.guaranteed_format_features(features);
            let colour = ff.allowed_usages.contains(TextureUsages::RENDER_ATTACHMENT)
                && !f.has_depth_aspect()
                && !f.has_stencil_aspect();
            // Formats that are no colour attachment at all are reported by the access check.
            !colour || ff.flags.contains(TextureFormatFeatureFlags::BLENDABLE)
        };
        for u in uses
            .iter()
            .filter(|u| matches!(u.access, Access::Color { .. }))
        {
            let r = &self.resources[u.resource.0 as usize];
            let ResourceDesc::Texture(t) = &r.desc else {
                continue;
            };
            if blendable(t.format, self.features) {
                continue;
            }
            let why = if blendable(t.format, self.features | Features::FLOAT32_BLENDABLE) {
                "32-bit float formats blend only with the feature `float32_blendable` (add it \
                 to `features`)"
            } else {
                "the format cannot be blended (use `blend: Replace`)"
            };
            let message = format!(
                "pass `{}` blends ({blend:?}) into `{}` ({}): {why}",
                p.name.value,
                r.name,
                format_name(t.format)
            );
            self.err(&u.origin, message);
        }
    }
}

fn filter_problem(
    f: TextureFormat,
    features: Features,
    flags: TextureFormatFeatureFlags,
) -> Option<String> {
    if flags.contains(TextureFormatFeatureFlags::FILTERABLE) {
        return None;
    }
    if f.has_depth_aspect() {
        return Some(
            "depth formats cannot be filtered; use Sampled with a comparison sampler".to_owned(),
        );
    }
    match f.sample_type(None, Some(features)) {
        Some(wgpu_types::TextureSampleType::Uint | wgpu_types::TextureSampleType::Sint) => {
            Some("integer formats cannot be filtered; use Sampled".to_owned())
        }
        Some(wgpu_types::TextureSampleType::Float { filterable: false })
            if f.sample_type(None, Some(Features::FLOAT32_FILTERABLE))
                == Some(wgpu_types::TextureSampleType::Float { filterable: true }) =>
        {
            Some(
                "32-bit float formats are filterable only with the feature `float32_filterable`"
                    .to_owned(),
            )
        }
        _ => Some("the format is not filterable".to_owned()),
    }
}
