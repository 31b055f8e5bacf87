//! Geometry declarations: vertex formats and index formats by name, one layout per name.

use crate::error::{Errors, GraphError};
use crate::flat::{DrawDef, GeometryDef};
use crate::plan::{DrawPass, GeometryLayout, VertexAttribute};
use crate::schema::{Blend, Cull, FrontFace, Topology};
use wgpu_types::{
    BlendComponent, BlendFactor, BlendOperation, BlendState, Face, IndexFormat, PrimitiveTopology,
    VertexFormat,
};

/// Every vertex format by its name in the graph file (wgpu's names, lower case).
const VERTEX_FORMATS: [(&str, VertexFormat); 41] = {
    use VertexFormat as F;
    [
        ("uint8", F::Uint8),
        ("uint8x2", F::Uint8x2),
        ("uint8x4", F::Uint8x4),
        ("sint8", F::Sint8),
        ("sint8x2", F::Sint8x2),
        ("sint8x4", F::Sint8x4),
        ("unorm8", F::Unorm8),
        ("unorm8x2", F::Unorm8x2),
        ("unorm8x4", F::Unorm8x4),
        ("snorm8", F::Snorm8),
        ("snorm8x2", F::Snorm8x2),
        ("snorm8x4", F::Snorm8x4),
        ("uint16", F::Uint16),
        ("uint16x2", F::Uint16x2),
        ("uint16x4", F::Uint16x4),
        ("sint16", F::Sint16),
        ("sint16x2", F::Sint16x2),
        ("sint16x4", F::Sint16x4),
        ("unorm16", F::Unorm16),
        ("unorm16x2", F::Unorm16x2),
        ("unorm16x4", F::Unorm16x4),
        ("snorm16", F::Snorm16),
        ("snorm16x2", F::Snorm16x2),
        ("snorm16x4", F::Snorm16x4),
        ("float16", F::Float16),
        ("float16x2", F::Float16x2),
        ("float16x4", F::Float16x4),
        ("float32", F::Float32),
        ("float32x2", F::Float32x2),
        ("float32x3", F::Float32x3),
        ("float32x4", F::Float32x4),
        ("uint32", F::Uint32),
        ("uint32x2", F::Uint32x2),
        ("uint32x3", F::Uint32x3),
        ("uint32x4", F::Uint32x4),
        ("sint32", F::Sint32),
        ("sint32x2", F::Sint32x2),
        ("sint32x3", F::Sint32x3),
        ("sint32x4", F::Sint32x4),
        ("unorm10-10-10-2", F::Unorm10_10_10_2),
        ("unorm8x4-bgra", F::Unorm8x4Bgra),
    ]
};

/// The graph-file name of a vertex format.
pub fn vertex_format_name(format: VertexFormat) -> &'static str {
    VERTEX_FORMATS
        .iter()
        .find(|(_, f)| *f == format)
        .map_or("?", |(n, _)| n)
}

/// The layouts of every declaration, and the names whose declaration failed (so passes
/// drawing them are not reported again); a name declared twice must declare the same layout.
pub(super) fn geometry_layouts(
    defs: &[GeometryDef],
    errors: &mut Errors,
) -> (Vec<GeometryLayout>, Vec<String>) {
    let mut layouts: Vec<GeometryLayout> = Vec::new();
    let mut failed = Vec::new();
    for def in defs {
        let Some(layout) = layout(def, errors) else {
            failed.push(def.name.value.clone());
            continue;
        };
        match layouts.iter().find(|l| l.name == layout.name) {
            Some(first) if !same_layout(first, &layout) => errors.push(GraphError::at(
                &def.name.location,
                format!(
                    "geometry `{}` is declared again with another layout (first at {})",
                    layout.name, first.origin
                ),
            )),
            Some(_) => {}
            None => layouts.push(layout),
        }
    }
    (layouts, failed)
}

fn same_layout(a: &GeometryLayout, b: &GeometryLayout) -> bool {
    a.index == b.index
        && a.attributes.len() == b.attributes.len()
        && a.attributes
            .iter()
            .zip(&b.attributes)
            .all(|(x, y)| x.name == y.name && x.format == y.format)
}

fn layout(def: &GeometryDef, errors: &mut Errors) -> Option<GeometryLayout> {
    let mut ok = true;
    let mut attributes: Vec<VertexAttribute> = Vec::new();
    for (name, format) in &def.attributes {
        if attributes.iter().any(|a| a.name == name.value) {
            errors.push(GraphError::at(
                &name.location,
                format!(
                    "geometry `{}` declares attribute `{}` twice",
                    def.name.value, name.value
                ),
            ));
            ok = false;
            continue;
        }
        match VERTEX_FORMATS.iter().find(|(n, _)| *n == format.value) {
            Some((_, f)) => attributes.push(VertexAttribute {
                name: name.value.clone(),
                format: *f,
                origin: name.location.clone(),
            }),
            None => {
                let known: Vec<&str> = VERTEX_FORMATS.iter().map(|(n, _)| *n).collect();
                errors.push(GraphError::at(
                    &format.location,
                    format!(
                        "unknown vertex format `{}` (expected one of: {})",
                        format.value,
                        known.join(", ")
                    ),
                ));
                ok = false;
            }
        }
    }
    if attributes.is_empty() && ok {
        errors.push(GraphError::at(
            &def.name.location,
            format!("geometry `{}` declares no attributes", def.name.value),
        ));
        ok = false;
    }
    let index = match def.index.as_ref().map(|i| (i, i.value.as_str())) {
        None => None,
        Some((_, "uint16")) => Some(IndexFormat::Uint16),
        Some((_, "uint32")) => Some(IndexFormat::Uint32),
        Some((at, other)) => {
            errors.push(GraphError::at(
                &at.location,
                format!("unknown index format `{other}` (expected uint16 or uint32)"),
            ));
            ok = false;
            None
        }
    };
    ok.then(|| GeometryLayout {
        name: def.name.value.clone(),
        attributes,
        index,
        origin: def.name.location.clone(),
    })
}

/// A `Draw` pass's geometry index and fixed-function state; the biases are evaluated by the
/// caller.
pub(super) fn draw_pass(
    def: &DrawDef,
    geometry: usize,
    depth_bias: i32,
    slope_bias: f32,
) -> DrawPass {
    DrawPass {
        geometry,
        only: def.only.clone(),
        topology: match def.topology {
            Topology::TriangleList => PrimitiveTopology::TriangleList,
            Topology::TriangleStrip => PrimitiveTopology::TriangleStrip,
            Topology::LineList => PrimitiveTopology::LineList,
            Topology::LineStrip => PrimitiveTopology::LineStrip,
            Topology::PointList => PrimitiveTopology::PointList,
        },
        cull: match def.cull {
            Cull::None => None,
            Cull::Front => Some(Face::Front),
            Cull::Back => Some(Face::Back),
        },
        front_face: match def.front_face {
            FrontFace::Ccw => wgpu_types::FrontFace::Ccw,
            FrontFace::Cw => wgpu_types::FrontFace::Cw,
        },
        depth_bias,
        slope_bias,
        blend: blend_state(def.blend),
    }
}

/// The blend state of every colour target of a draw; `None` overwrites.
pub(super) fn blend_state(blend: Blend) -> Option<BlendState> {
    match blend {
        Blend::Replace => None,
        Blend::Alpha => Some(BlendState::ALPHA_BLENDING),
        Blend::Additive => Some(BlendState {
            color: add(),
            alpha: add(),
        }),
    }
}

fn add() -> BlendComponent {
    BlendComponent {
        src_factor: BlendFactor::One,
        dst_factor: BlendFactor::One,
        operation: BlendOperation::Add,
    }
}
