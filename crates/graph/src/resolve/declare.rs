//! Resource declarations evaluated into descriptors: extents, formats, mips, sizes, roles.

use super::roles::Roles;
use crate::counts::{count, count32};
use crate::error::{Errors, GraphError};
use crate::flat::{BufferDef, ExprAt, TextureDef};
use crate::formats::{parse_format, texture_bytes};
use crate::limits::Limits;
use crate::plan::{
    BufferDesc, BufferUsages, Features, Location, ResourceDesc, Role, TextureDesc,
    TextureDimension, TextureUsages,
};
use crate::schema::Dimension;
use std::collections::BTreeMap;

/// A declared resource with its evaluated descriptor.
#[derive(Debug, Clone)]
pub(crate) struct Declared {
    pub name: String,
    pub origin: Location,
    pub role: Role,
    /// Listed in `exports` (an import may be exported too).
    pub exported: bool,
    pub desc: ResourceDesc,
    pub bytes: u64,
    /// Where the figure its bytes come from was written: a buffer's size, a texture's width.
    pub size_at: Location,
}

impl Declared {
    /// Whether the frame starts with meaningful contents (host-provided or last frame's).
    pub fn has_initial_contents(&self) -> bool {
        matches!(self.role, Role::Import | Role::History)
    }
}

/// A texture's descriptor, or `None` (with errors) when it does not evaluate.
pub(crate) fn texture(
    t: &TextureDef,
    params: &BTreeMap<String, f64>,
    features: Features,
    limits: &Limits,
    roles: &Roles,
    errors: &mut Errors,
) -> Option<Declared> {
    let name = &t.name.value;
    let format = parse_format(&t.format.value);
    if format.is_none() {
        errors.push(GraphError::at(
            &t.format.location,
            format!(
                "unknown texture format `{}` of `{name}` (expected a wgpu-types name such as \
                 `rgba16float`, `r32uint` or `depth32float`)",
                t.format.value
            ),
        ));
    }
    let mut dim =
        |e: &ExprAt, what: &str| match count32(e, params, &format!("{what} of `{name}`"), 1.0) {
            Ok(v) => Some(v),
            Err(err) => {
                errors.push(err);
                None
            }
        };
    let x = &t.extent;
    let (w, h, d, layers, mips) = (
        dim(&x.width, "width"),
        dim(&x.height, "height"),
        dim(&x.depth, "depth"),
        dim(&x.layers, "layers"),
        dim(&x.mips, "mips"),
    );
    let (format, w, h, d, layers, mips) = (format?, w?, h?, d?, layers?, mips?);
    let (dimension, third) = match t.dimension {
        Dimension::D2 => {
            if d != 1 {
                errors.push(GraphError::at(
                    &x.depth.location,
                    format!("`{name}` is 2D: depth must be 1 (use `layers` or `dimension: D3`)"),
                ));
            }
            (TextureDimension::D2, layers)
        }
        Dimension::D3 => {
            if layers != 1 {
                errors.push(GraphError::at(
                    &x.layers.location,
                    format!("`{name}` is 3D: layers must be 1"),
                ));
            }
            (TextureDimension::D3, d)
        }
    };
    let (max, limit) = match dimension {
        TextureDimension::D3 => (limits.max_texture_dimension_3d, "max_texture_dimension_3d"),
        _ => (limits.max_texture_dimension_2d, "max_texture_dimension_2d"),
    };
    let mut within = true;
    let mut over = |v: u32, e: &ExprAt, what: &str, max: u32, limit: &str| {
        if v > max {
            within = false;
            errors.push(GraphError::at(
                &e.location,
                format!(
                    "{what} of `{name}` `{}` gives {v}: over the device's {limit} {max}",
                    e.text
                ),
            ));
        }
    };
    over(w, &x.width, "width", max, limit);
    over(h, &x.height, "height", max, limit);
    match dimension {
        TextureDimension::D3 => over(d, &x.depth, "depth", max, limit),
        _ => over(
            layers,
            &x.layers,
            "layers",
            limits.max_texture_array_layers,
            "max_texture_array_layers",
        ),
    }
    if !within {
        return None;
    }
    let largest = match dimension {
        TextureDimension::D3 => w.max(h).max(d),
        _ => w.max(h),
    };
    let max_mips = 32 - largest.leading_zeros();
    if mips > max_mips {
        errors.push(GraphError::at(
            &x.mips.location,
            format!(
                "`{name}` has {mips} mips but a {largest}-texel extent allows at most {max_mips}"
            ),
        ));
        return None;
    }
    let required = format.required_features();
    if !features.contains(required) {
        errors.push(GraphError::at(
            &t.format.location,
            format!(
                "format `{}` of `{name}` needs the feature(s) {required:?}; add it to `features`",
                t.format.value
            ),
        ));
    }
    let size = [w, h, third];
    let role = roles.role(name, t.history, &t.name.location, errors);
    Some(Declared {
        name: name.clone(),
        origin: t.name.location.clone(),
        role,
        exported: roles.exports.contains(name),
        bytes: texture_bytes(format, dimension, size, mips),
        size_at: x.width.location.clone(),
        desc: ResourceDesc::Texture(TextureDesc {
            format,
            dimension,
            size,
            mip_level_count: mips,
            usage: TextureUsages::empty(),
        }),
    })
}

/// A buffer's descriptor, or `None` (with errors) when its size does not evaluate.
pub(crate) fn buffer(
    b: &BufferDef,
    params: &BTreeMap<String, f64>,
    limits: &Limits,
    roles: &Roles,
    errors: &mut Errors,
) -> Option<Declared> {
    let name = &b.name.value;
    let size = match count(&b.size, params, &format!("size of `{name}`"), 4.0) {
        Ok(v) => v,
        Err(e) => {
            errors.push(e);
            return None;
        }
    };
    if !size.is_multiple_of(4) {
        errors.push(GraphError::at(
            &b.size.location,
            format!("size of `{name}` is {size} bytes: expected a multiple of 4"),
        ));
    }
    if size > limits.max_buffer_size {
        errors.push(GraphError::at(
            &b.size.location,
            format!(
                "size of `{name}` `{}` gives {size} bytes: over the device's max_buffer_size {}",
                b.size.text, limits.max_buffer_size
            ),
        ));
        return None;
    }
    let role = roles.role(name, b.history, &b.name.location, errors);
    Some(Declared {
        name: name.clone(),
        origin: b.name.location.clone(),
        role,
        exported: roles.exports.contains(name),
        bytes: size,
        size_at: b.size.location.clone(),
        desc: ResourceDesc::Buffer(BufferDesc {
            size,
            usage: BufferUsages::empty(),
        }),
    })
}
