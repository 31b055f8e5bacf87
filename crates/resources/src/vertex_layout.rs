//! A `Draw` pass's vertex inputs, reflected from its vertex entry point, matched by name with
//! its geometry's declared attributes: each input needs an attribute of a format the input's
//! scalar type reads; each attribute the shader reads becomes one vertex buffer.

use crate::error::LoadError;
use epigraph_graph::plan::{GeometryLayout, Pass};
use epigraph_graph::vertex_format_name;
use std::path::Path;
use wgpu::VertexFormat;

/// One `@location` input of a vertex entry point.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct VertexInput {
    /// The argument or struct member name.
    pub name: String,
    /// `@location(n)`.
    pub location: u32,
    /// Its scalar kind.
    pub kind: naga::ScalarKind,
}

/// Every `@location` input of `entry` (arguments, and members of struct arguments), by
/// location.
pub fn vertex_inputs(module: &naga::Module, entry: &str) -> Vec<VertexInput> {
    let Some(ep) = module.entry_points.iter().find(|e| e.name == entry) else {
        return Vec::new();
    };
    let mut inputs = Vec::new();
    let mut add = |name: &Option<String>, ty: naga::Handle<naga::Type>, binding| {
        if let Some(naga::Binding::Location { location, .. }) = binding {
            if let Some(kind) = module.types[ty].inner.scalar_kind() {
                inputs.push(VertexInput {
                    name: name.clone().unwrap_or_default(),
                    location,
                    kind,
                });
            }
        }
    };
    for arg in &ep.function.arguments {
        match (&arg.binding, &module.types[arg.ty].inner) {
            (None, naga::TypeInner::Struct { members, .. }) => {
                for m in members {
                    add(&m.name, m.ty, m.binding.clone());
                }
            }
            (binding, _) => add(&arg.name, arg.ty, binding.clone()),
        }
    }
    inputs.sort_by_key(|i| i.location);
    inputs
}

/// The scalar kind a shader input must have to read `format`.
fn reads_as(format: VertexFormat) -> naga::ScalarKind {
    use VertexFormat as F;
    match format {
        F::Uint8
        | F::Uint8x2
        | F::Uint8x4
        | F::Uint16
        | F::Uint16x2
        | F::Uint16x4
        | F::Uint32
        | F::Uint32x2
        | F::Uint32x3
        | F::Uint32x4 => naga::ScalarKind::Uint,
        F::Sint8
        | F::Sint8x2
        | F::Sint8x4
        | F::Sint16
        | F::Sint16x2
        | F::Sint16x4
        | F::Sint32
        | F::Sint32x2
        | F::Sint32x3
        | F::Sint32x4 => naga::ScalarKind::Sint,
        _ => naga::ScalarKind::Float,
    }
}

fn kind_name(kind: naga::ScalarKind) -> &'static str {
    match kind {
        naga::ScalarKind::Uint => "u32",
        naga::ScalarKind::Sint => "i32",
        naga::ScalarKind::Float => "f32",
        naga::ScalarKind::Bool => "bool",
        naga::ScalarKind::AbstractInt | naga::ScalarKind::AbstractFloat => "abstract",
    }
}

/// For each input, by location, the index of the geometry attribute it reads; every input
/// without an attribute of its name, or of a format its type cannot read, is an error at the
/// pass naming the attribute's declaration.
pub fn match_inputs(
    pass: &Pass,
    shader: &Path,
    entry: &str,
    inputs: &[VertexInput],
    layout: &GeometryLayout,
) -> Result<Vec<usize>, Vec<LoadError>> {
    let mut slots = Vec::with_capacity(inputs.len());
    let mut errors = Vec::new();
    let error = |message: String| LoadError::Vertex {
        origin: pass.origin.clone(),
        pass: pass.name.clone(),
        message,
    };
    for input in inputs {
        let Some(index) = layout.attributes.iter().position(|a| a.name == input.name) else {
            let declared: Vec<&str> = layout.attributes.iter().map(|a| a.name.as_str()).collect();
            errors.push(error(format!(
                "shader `{}`, vertex entry `{entry}`: input `{}` (@location({})) has no \
                 attribute of that name in geometry `{}` (declared at {}: {})",
                shader.display(),
                input.name,
                input.location,
                layout.name,
                layout.origin,
                declared.join(", ")
            )));
            continue;
        };
        let attribute = &layout.attributes[index];
        if reads_as(attribute.format) != input.kind {
            errors.push(error(format!(
                "shader `{}`, vertex entry `{entry}`: input `{}` reads {} but attribute `{}` \
                 of geometry `{}` is {} (declared at {}), which a shader reads as {}",
                shader.display(),
                input.name,
                kind_name(input.kind),
                attribute.name,
                layout.name,
                vertex_format_name(attribute.format),
                attribute.origin,
                kind_name(reads_as(attribute.format))
            )));
            continue;
        }
        slots.push(index);
    }
    if errors.is_empty() {
        Ok(slots)
    } else {
        Err(errors)
    }
}
