//! Host geometry for `Draw` passes: vertex buffers by attribute name, an optional index buffer
//! and a list of draws, checked against the graph's declared layout when registered.

use epigraph_graph::plan::GeometryLayout;
use epigraph_graph::vertex_format_name;
use std::ops::Range;

/// What the host registers under a geometry name ([`crate::Executor::set_geometry`]).
#[derive(Debug, Clone)]
pub struct Geometry {
    /// One buffer per declared attribute, by attribute name (VERTEX usage, tightly packed).
    pub attributes: Vec<(String, wgpu::Buffer)>,
    /// The index buffer (INDEX usage), when the layout declares an index format.
    pub index: Option<wgpu::Buffer>,
    /// The draws, in order.
    pub draws: Vec<DrawRange>,
}

/// One draw: a range of indices (indexed geometry) or of vertices, and of instances.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DrawRange {
    /// First index (or vertex).
    pub first: u32,
    /// Index (or vertex) count.
    pub count: u32,
    /// Added to every index (indexed geometry only).
    pub base_vertex: i32,
    /// Instances; the shader's `@builtin(instance_index)` runs over them, e.g. to read
    /// per-draw data from a storage buffer.
    pub instances: Range<u32>,
    /// Tags a `Draw(only: ...)` pass selects by (e.g. `shadow_casters`).
    pub tags: Vec<String>,
}

/// Why a geometry does not match its declaration.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum GeometryError {
    /// No geometry of that name is declared.
    #[error("no geometry named `{name}` in the plan (declared: {declared})")]
    Unknown {
        /// The name.
        name: String,
        /// The declared names.
        declared: String,
    },
    /// The buffers or draws disagree with the layout.
    #[error("geometry `{name}` (declared at {declared_at}): {message}")]
    Mismatch {
        /// The name.
        name: String,
        /// Where the layout is declared.
        declared_at: String,
        /// What disagrees.
        message: String,
    },
    /// A `Draw` pass's geometry was never registered.
    #[error("geometry `{name}` has not been set (call set_geometry); pass `{pass}` draws it")]
    Missing {
        /// The name.
        name: String,
        /// The pass.
        pass: String,
    },
}

/// A checked geometry: attribute buffers in declaration order.
#[derive(Debug, Clone)]
pub(crate) struct Stored {
    pub attributes: Vec<wgpu::Buffer>,
    pub index: Option<(wgpu::Buffer, wgpu::IndexFormat)>,
    pub draws: Vec<DrawRange>,
}

/// `geometry` checked against `layout`: every declared attribute and no other, buffer usages
/// and sizes, the index buffer's presence, and every draw inside the buffers.
pub(crate) fn check(layout: &GeometryLayout, geometry: &Geometry) -> Result<Stored, GeometryError> {
    let fail = |message: String| GeometryError::Mismatch {
        name: layout.name.clone(),
        declared_at: layout.origin.to_string(),
        message,
    };
    if let Some((extra, _)) = geometry
        .attributes
        .iter()
        .find(|(n, _)| !layout.attributes.iter().any(|a| a.name == *n))
    {
        let declared: Vec<&str> = layout.attributes.iter().map(|a| a.name.as_str()).collect();
        return Err(fail(format!(
            "attribute `{extra}` is not declared (declared: {})",
            declared.join(", ")
        )));
    }
    let mut attributes = Vec::with_capacity(layout.attributes.len());
    let mut vertices = u64::MAX;
    for a in &layout.attributes {
        let Some((_, buffer)) = geometry.attributes.iter().find(|(n, _)| *n == a.name) else {
            return Err(fail(format!("attribute `{}` has no buffer", a.name)));
        };
        if !buffer.usage().contains(wgpu::BufferUsages::VERTEX) {
            return Err(fail(format!(
                "the buffer of `{}` lacks VERTEX usage",
                a.name
            )));
        }
        let stride = a.format.size();
        if buffer.size() % stride != 0 {
            return Err(fail(format!(
                "the buffer of `{}` is {} bytes, not a whole number of {} ({stride} bytes)",
                a.name,
                buffer.size(),
                vertex_format_name(a.format)
            )));
        }
        vertices = vertices.min(buffer.size() / stride);
        attributes.push(buffer.clone());
    }
    let index = match (layout.index, &geometry.index) {
        (Some(format), Some(buffer)) => {
            if !buffer.usage().contains(wgpu::BufferUsages::INDEX) {
                return Err(fail("the index buffer lacks INDEX usage".into()));
            }
            Some((buffer.clone(), format))
        }
        (None, None) => None,
        (Some(_), None) => {
            return Err(fail(
                "the layout is indexed: it needs an index buffer".into(),
            ))
        }
        (None, Some(_)) => return Err(fail("the layout declares no index format".into())),
    };
    let (limit, unit) = match &index {
        Some((buffer, format)) => (buffer.size() / format.byte_size() as u64, "indices"),
        None => (vertices, "vertices"),
    };
    for (i, d) in geometry.draws.iter().enumerate() {
        let end = u64::from(d.first) + u64::from(d.count);
        if end > limit {
            return Err(fail(format!(
                "draw {i} reads {unit} {}..{end}, past the buffers' {limit}",
                d.first
            )));
        }
    }
    Ok(Stored {
        attributes,
        index,
        draws: geometry.draws.clone(),
    })
}
