//! The flattened graph: every subgraph included, every name resolved to its full name, every
//! item carrying the file, line and column it was written at. Input of [`crate::compile`].

use crate::plan::Location;
use crate::schema::{ColorLoad, DepthLoad, DepthWrite, Dimension, RangeDecl};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// A value and where it was written.
#[derive(Debug, Clone, PartialEq)]
pub struct At<T> {
    /// The value.
    pub value: T,
    /// Where it starts.
    pub location: Location,
}

/// Expression text and the location of its first character (inside the quotes).
#[derive(Debug, Clone, PartialEq)]
pub struct ExprAt {
    /// The expression as written.
    pub text: String,
    /// Where its first character is.
    pub location: Location,
}

impl ExprAt {
    /// The location of a character offset inside the expression.
    pub fn location_at(&self, offset: usize) -> Location {
        let mut at = self.location.clone();
        at.column = at
            .column
            .saturating_add(u32::try_from(offset).unwrap_or(u32::MAX));
        at
    }
}

/// A parameter definition that won over the others of the same name.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamDef {
    /// Its default value.
    pub value: ExprAt,
}

/// A flattened graph: the input of [`crate::compile`].
#[derive(Debug, Clone, PartialEq)]
pub struct GraphDesc {
    /// The root file.
    pub file: PathBuf,
    /// One global parameter namespace; the local parameters of a repeated subgraph's copy
    /// carry its prefix (`light_3/point_light`).
    pub params: BTreeMap<String, ParamDef>,
    /// Declared parameter ranges, each with where it was written (the first file's wins).
    pub ranges: BTreeMap<String, At<RangeDecl>>,
    /// Feature names.
    pub features: Vec<At<String>>,
    /// Uniform block names the host registers (a subgraph's `uniforms` mapping applied).
    pub uniforms: Vec<At<String>>,
    /// Geometry declarations (host-registered, not prefixed by subgraph).
    pub geometry: Vec<GeometryDef>,
    /// Every texture, full names.
    pub textures: Vec<TextureDef>,
    /// Every buffer, full names.
    pub buffers: Vec<BufferDef>,
    /// The root's imports.
    pub imports: Vec<At<String>>,
    /// The root's exports.
    pub exports: Vec<At<String>>,
    /// Every pass in flattened declaration order: a file's own passes, then its subgraphs'.
    pub passes: Vec<PassDef>,
    /// Subgraph imports and the parent resources that feed them, checked by the compiler.
    pub bindings: Vec<ImportBinding>,
}

/// A geometry declaration.
#[derive(Debug, Clone, PartialEq)]
pub struct GeometryDef {
    /// Name and where it was declared.
    pub name: At<String>,
    /// Attribute names and format names.
    pub attributes: Vec<(At<String>, At<String>)>,
    /// Index format name.
    pub index: Option<At<String>>,
}

/// A `Draw` pass as declared.
#[derive(Debug, Clone, PartialEq)]
pub struct DrawDef {
    /// The geometry's name.
    pub geometry: At<String>,
    /// The draw tag it is restricted to.
    pub only: Option<String>,
    /// Primitive assembly.
    pub topology: crate::schema::Topology,
    /// Faces discarded.
    pub cull: crate::schema::Cull,
    /// Front-face winding.
    pub front_face: crate::schema::FrontFace,
    /// Constant depth bias.
    pub depth_bias: ExprAt,
    /// Slope-scaled depth bias.
    pub slope_bias: ExprAt,
    /// Colour blending.
    pub blend: crate::schema::Blend,
}

/// A texture declaration.
#[derive(Debug, Clone, PartialEq)]
pub struct TextureDef {
    /// Full name and where it was declared.
    pub name: At<String>,
    /// Format name.
    pub format: At<String>,
    /// Width, height, depth, layers and mips.
    pub extent: TextureExtent,
    /// 2D or 3D.
    pub dimension: Dimension,
    /// Kept across frames.
    pub history: bool,
}

/// A texture's size expressions.
#[derive(Debug, Clone, PartialEq)]
pub struct TextureExtent {
    /// Width.
    pub width: ExprAt,
    /// Height.
    pub height: ExprAt,
    /// Depth (3D).
    pub depth: ExprAt,
    /// Array layers (2D).
    pub layers: ExprAt,
    /// Mip levels.
    pub mips: ExprAt,
}

/// A buffer declaration.
#[derive(Debug, Clone, PartialEq)]
pub struct BufferDef {
    /// Full name and where it was declared.
    pub name: At<String>,
    /// Byte size.
    pub size: ExprAt,
    /// Kept across frames.
    pub history: bool,
}

/// A resource name in a pass: the full name and the name as written in its file.
#[derive(Debug, Clone, PartialEq)]
pub struct NameRef {
    /// Full name in the flattened graph.
    pub full: String,
    /// As written (what WGSL globals bind to).
    pub local: String,
    /// Where it was written.
    pub location: Location,
}

/// How a pass touches a resource, as declared.
#[derive(Debug, Clone, PartialEq)]
pub enum UseKind {
    /// `Sampled`.
    Sampled,
    /// `Filtered`.
    Filtered,
    /// `StorageRead`.
    StorageRead,
    /// `StorageWrite`.
    StorageWrite,
    /// `StorageReadWrite`.
    StorageReadWrite,
    /// `Color`.
    Color(ColorLoad),
    /// `Depth`.
    Depth(DepthLoad, DepthWrite),
    /// `Uniform` (the name is a uniform block, not a resource).
    Uniform,
}

/// One declared access.
#[derive(Debug, Clone, PartialEq)]
pub struct UseDef {
    /// The access.
    pub kind: UseKind,
    /// The resource or uniform block; `local` is the WGSL global it binds to (the view's
    /// `binding` when written), a uniform's `full` the host's block.
    pub name: NameRef,
    /// The mips and layers it sees, when written.
    pub view: Option<ViewDef>,
    /// Where the access starts.
    pub location: Location,
}

/// A texture view as declared: each bound an expression, unset ones defaulted by the access.
#[derive(Debug, Clone, PartialEq)]
pub struct ViewDef {
    /// First mip.
    pub mip: Option<ExprAt>,
    /// Mip count.
    pub mips: Option<ExprAt>,
    /// First layer.
    pub layer: Option<ExprAt>,
    /// Layer count.
    pub layers: Option<ExprAt>,
    /// Where the view starts.
    pub location: Location,
}

/// A dispatch as declared.
#[derive(Debug, Clone, PartialEq)]
pub enum DispatchDef {
    /// Workgroup counts.
    Groups([ExprAt; 3]),
    /// Thread counts.
    Threads([ExprAt; 3]),
    /// Indirect arguments.
    Indirect(NameRef, ExprAt),
}

/// A pass kind as declared.
#[derive(Debug, Clone, PartialEq)]
pub enum PassKindDef {
    /// Compute.
    Compute(DispatchDef),
    /// Full-screen triangle.
    Fullscreen,
    /// Draw.
    Render {
        /// Vertex count.
        vertices: ExprAt,
        /// Instance count.
        instances: ExprAt,
        /// Colour blending.
        blend: crate::schema::Blend,
    },
    /// Draws of host geometry (boxed: the other variants are small).
    Draw(Box<DrawDef>),
    /// Copy.
    Copy {
        /// Source.
        from: NameRef,
        /// Destination.
        to: NameRef,
        /// Texture rectangle (boxed: the other variants are small).
        region: Option<Box<RectDef>>,
    },
}

/// A rectangle's expressions and where it was written.
#[derive(Debug, Clone, PartialEq)]
pub struct RectDef {
    /// Left, top, width, height.
    pub xywh: [ExprAt; 4],
    /// The rectangle as written.
    pub location: Location,
}

/// A pass declaration.
#[derive(Debug, Clone, PartialEq)]
pub struct PassDef {
    /// Full name.
    pub name: At<String>,
    /// Kind.
    pub kind: PassKindDef,
    /// WGSL file.
    pub shader: Option<At<String>>,
    /// Entry point.
    pub entry: Option<At<String>>,
    /// Vertex entry point.
    pub vertex_entry: Option<At<String>>,
    /// Accesses.
    pub uses: Vec<UseDef>,
    /// Condition.
    pub enabled_if: Option<ExprAt>,
    /// Draw rectangle.
    pub viewport: Option<RectDef>,
    /// Pipeline-overridable constants: name (where written) and value.
    pub constants: Vec<(At<String>, ExprAt)>,
    /// Preprocessor defines: name (where written) and value.
    pub defines: Vec<(At<String>, ExprAt)>,
    /// Stage name for per-stage timing.
    pub stage: Option<At<String>>,
}

/// A subgraph import fed by a parent resource; the formats must agree.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportBinding {
    /// The child's declaration of the import (format as the child expects it).
    pub expected_format: Option<At<String>>,
    /// The child's import name as written.
    pub import: String,
    /// Full name of the parent resource.
    pub parent: String,
    /// The mapping in the parent file.
    pub location: Location,
}
