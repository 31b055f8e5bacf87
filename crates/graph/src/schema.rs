//! The graph file as written: a serde mirror of the RON schema, version 1.
//!
//! Nothing here is validated beyond RON syntax and field names; `compile` resolves names,
//! evaluates expressions and reports every semantic error with its source position.

use serde::{de, Deserialize, Deserializer};
use std::collections::BTreeMap;
use std::fmt;

/// The schema version this crate reads.
pub const SCHEMA_VERSION: u32 = 1;

/// One graph file (`graphs/*.ron`).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraphFile {
    /// Must equal [`SCHEMA_VERSION`].
    pub version: u32,
    /// Named parameters with their default values (numbers, booleans or expressions).
    #[serde(default)]
    pub params: BTreeMap<String, Expr>,
    /// The values a parameter may take, by name (`"samples": (min: 1, integer: true)`):
    /// overrides and defaults outside them are errors.
    #[serde(default)]
    pub ranges: BTreeMap<String, RangeDecl>,
    /// wgpu feature names (snake case, e.g. `"float32_filterable"`) the graph needs.
    #[serde(default)]
    pub features: Vec<String>,
    /// Uniform blocks the host registers by name (plain `bytemuck` structs).
    #[serde(default)]
    pub uniforms: Vec<String>,
    /// Geometry the host registers by name (vertex and index buffers and a draw list) for
    /// `Draw` passes.
    #[serde(default)]
    pub geometry: Vec<GeometryDecl>,
    /// Texture declarations.
    #[serde(default)]
    pub textures: Vec<TextureDecl>,
    /// Buffer declarations.
    #[serde(default)]
    pub buffers: Vec<BufferDecl>,
    /// Resources the host provides (back buffer, depth, shadow map, ...).
    #[serde(default)]
    pub imports: Vec<String>,
    /// Resources the graph hands back; culling keeps exactly what these depend on.
    #[serde(default)]
    pub exports: Vec<String>,
    /// Other graph files included as subgraphs.
    #[serde(default)]
    pub subgraphs: Vec<SubgraphDecl>,
    /// Passes in declaration order (declaration order breaks ordering ties).
    #[serde(default)]
    pub passes: Vec<PassDecl>,
}

/// The values a parameter may take: bounds inclusive, either may be left out.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RangeDecl {
    /// Smallest allowed value.
    #[serde(default)]
    pub min: Option<f64>,
    /// Largest allowed value.
    #[serde(default)]
    pub max: Option<f64>,
    /// Only whole numbers.
    #[serde(default)]
    pub integer: bool,
}

/// An arithmetic expression over parameters, written as a RON string, number or boolean.
#[derive(Debug, Clone, PartialEq)]
pub struct Expr(pub String);

impl<'de> Deserialize<'de> for Expr {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl de::Visitor<'_> for V {
            type Value = Expr;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("an expression: a string, a number or a boolean")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Expr, E> {
                Ok(Expr(v.to_owned()))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Expr, E> {
                Ok(Expr(v.to_string()))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Expr, E> {
                Ok(Expr(v.to_string()))
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Expr, E> {
                Ok(Expr(format!("{v:?}")))
            }
            fn visit_bool<E: de::Error>(self, v: bool) -> Result<Expr, E> {
                Ok(Expr(if v { "1" } else { "0" }.to_owned()))
            }
        }
        d.deserialize_any(V)
    }
}

impl Expr {
    /// The constant `1`, the default of optional extents and counts.
    pub fn one() -> Self {
        Expr("1".to_owned())
    }
    /// The constant `0`.
    pub fn zero() -> Self {
        Expr("0".to_owned())
    }
}

/// Texture dimensionality.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
pub enum Dimension {
    /// 2D texture, optionally with array layers.
    #[default]
    D2,
    /// 3D texture.
    D3,
}

/// A texture resource.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TextureDecl {
    /// Unique name; WGSL globals with this name bind to it.
    pub name: String,
    /// wgpu format name as wgpu-types spells it (`"rgba16float"`, `"depth32float"`, ...).
    pub format: String,
    /// Width in texels.
    pub width: Expr,
    /// Height in texels.
    #[serde(default = "Expr::one")]
    pub height: Expr,
    /// Depth in texels (3D only).
    #[serde(default = "Expr::one")]
    pub depth: Expr,
    /// Array layers (2D only).
    #[serde(default = "Expr::one")]
    pub layers: Expr,
    /// Mip level count.
    #[serde(default = "Expr::one")]
    pub mips: Expr,
    /// 2D or 3D.
    #[serde(default)]
    pub dimension: Dimension,
    /// Kept from one frame to the next: never aliased.
    #[serde(default)]
    pub history: bool,
}

/// A buffer resource.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BufferDecl {
    /// Unique name; WGSL globals with this name bind to it.
    pub name: String,
    /// Size in bytes.
    pub size: Expr,
    /// Kept from one frame to the next: never aliased.
    #[serde(default)]
    pub history: bool,
}

/// Another graph file included as a subgraph; its names are prefixed with `name/`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SubgraphDecl {
    /// Prefix of every resource and pass of the subgraph.
    pub name: String,
    /// Path of the included graph file, relative to the including file.
    pub file: String,
    /// Parameter overrides, evaluated in the including graph's scope.
    #[serde(default)]
    pub params: BTreeMap<String, Expr>,
    /// Child import name -> resource of the including graph that feeds it.
    #[serde(default)]
    pub imports: BTreeMap<String, String>,
    /// Child export name -> the name it takes in the including graph.
    #[serde(default)]
    pub exports: BTreeMap<String, String>,
    /// Child uniform block name (one its `uniforms` lists) -> the block the host registers
    /// that its passes, and those of its own subgraphs, bind instead (`{ "light": "light3" }`).
    #[serde(default)]
    pub uniforms: BTreeMap<String, String>,
    /// Includes the file once per index value: `{index}` in `name` and in the values of
    /// `imports`, `exports` and `uniforms` becomes the value, the index is a number in the
    /// `params` expressions, and the mapped parameters are the copy's own (local).
    #[serde(default)]
    pub repeat: Option<RepeatDecl>,
}

/// One pass.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PassDecl {
    /// Unique name, used as the debug label.
    pub name: String,
    /// What the pass records.
    pub kind: PassKindDecl,
    /// WGSL file relative to the shader root (`shaders/`); not used by `Copy`.
    #[serde(default)]
    pub shader: Option<String>,
    /// Compute or fragment entry point.
    #[serde(default)]
    pub entry: Option<String>,
    /// Vertex entry point of a `Render` pass (`Fullscreen` draws a built-in triangle).
    #[serde(default)]
    pub vertex_entry: Option<String>,
    /// Typed accesses to resources and uniform blocks.
    #[serde(default)]
    pub uses: Vec<UseDecl>,
    /// The pass exists only where this expression is non-zero (graph variants in one file).
    #[serde(default)]
    pub enabled_if: Option<Expr>,
    /// Draws only: the attachment rectangle drawn to (viewport and scissor); default whole.
    #[serde(default)]
    pub viewport: Option<RectDecl>,
    /// Values of the shader's pipeline-overridable constants (WGSL `override`), by name.
    #[serde(default)]
    pub constants: BTreeMap<String, Expr>,
    /// Preprocessor defines the shader's `#if NAME` / `#if !NAME` test (non-zero is true), by
    /// name: one file serves every permutation, each binding only what it reads.
    #[serde(default)]
    pub defines: BTreeMap<String, Expr>,
    /// The stage the pass belongs to (`"ray march"`), a free name: per-stage timing sums the
    /// passes of one stage. A subgraph's passes keep their own.
    #[serde(default)]
    pub stage: Option<String>,
    /// Unrolls the pass once per value of an index: `{index}` in its name becomes the value,
    /// and so does the index wherever its expressions name it. Consecutive passes with the
    /// same repeat unroll together, value by value (all of them for the first value, then for
    /// the next).
    #[serde(default)]
    pub repeat: Option<RepeatDecl>,
}

/// The index of a repeated pass or subgraph and its values, `from ..= to` (integers fixed when
/// the file is read; copies the parameters do not need are culled by their `enabled_if`).
#[derive(Debug, Clone, PartialEq, Eq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RepeatDecl {
    /// The index's name, an identifier; within the pass (a subgraph's `params`) it hides a
    /// parameter of that name.
    pub index: String,
    /// First value.
    pub from: i64,
    /// Last value (inclusive).
    pub to: i64,
}

/// A rectangle of texels of mip 0, layer 0.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RectDecl {
    /// Left edge.
    pub x: Expr,
    /// Top edge.
    pub y: Expr,
    /// Width in texels.
    pub width: Expr,
    /// Height in texels.
    pub height: Expr,
}

/// A geometry's vertex layout: one vertex buffer per attribute, an optional index buffer.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeometryDecl {
    /// The name the host registers it under.
    pub name: String,
    /// Attributes by name, each in its own buffer: the vertex shader's inputs of the same
    /// names read them.
    pub attributes: Vec<AttributeDecl>,
    /// `"uint16"` or `"uint32"` for indexed draws; none draws vertex ranges.
    #[serde(default)]
    pub index: Option<String>,
}

/// One vertex attribute.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AttributeDecl {
    /// The vertex shader input's name.
    pub name: String,
    /// wgpu's vertex format name in snake case (`"float32x3"`, `"unorm8x4"`, `"uint32"`).
    pub format: String,
}

/// Primitive assembly of a `Draw` pass.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
pub enum Topology {
    /// Independent triangles.
    #[default]
    TriangleList,
    /// A triangle strip.
    TriangleStrip,
    /// Independent lines.
    LineList,
    /// A line strip.
    LineStrip,
    /// Points.
    PointList,
}

/// Which faces a `Draw` pass discards.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
pub enum Cull {
    /// Draw both.
    #[default]
    None,
    /// Discard front faces.
    Front,
    /// Discard back faces.
    Back,
}

/// The winding of front faces.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
pub enum FrontFace {
    /// Counter-clockwise.
    #[default]
    Ccw,
    /// Clockwise.
    Cw,
}

/// How a `Draw` or `Render` pass combines its colour with the attachment's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
pub enum Blend {
    /// Overwrite.
    #[default]
    Replace,
    /// Source over, by the source alpha.
    Alpha,
    /// Add.
    Additive,
}

/// Pass kinds.
#[derive(Debug, Clone, Deserialize)]
pub enum PassKindDecl {
    /// A compute dispatch.
    Compute {
        /// Workgroup counts, thread counts or an indirect argument buffer.
        dispatch: DispatchDecl,
    },
    /// One full-screen triangle over the colour/depth attachments.
    Fullscreen,
    /// A general draw with a vertex and a fragment entry point.
    Render {
        /// Vertex count.
        vertices: Expr,
        /// Instance count.
        #[serde(default = "Expr::one")]
        instances: Expr,
        /// Colour blending.
        #[serde(default)]
        blend: Blend,
    },
    /// The host's geometry: each of its draws (or those tagged `only`) with the pass's
    /// vertex and fragment entry points.
    Draw {
        /// A geometry declared in `geometry`.
        geometry: String,
        /// Only the draws the host tagged so (e.g. `"shadow_casters"`); all by default.
        #[serde(default)]
        only: Option<String>,
        /// Primitive assembly.
        #[serde(default)]
        topology: Topology,
        /// Faces discarded.
        #[serde(default)]
        cull: Cull,
        /// Front-face winding.
        #[serde(default)]
        front_face: FrontFace,
        /// Constant depth bias, in the depth format's smallest steps.
        #[serde(default = "Expr::zero")]
        depth_bias: Expr,
        /// Depth bias per unit of depth slope.
        #[serde(default = "Expr::zero")]
        slope_bias: Expr,
        /// Colour blending.
        #[serde(default)]
        blend: Blend,
    },
    /// A whole-resource copy, or of one texture rectangle to the same place in another.
    Copy {
        /// Source resource.
        from: String,
        /// Destination resource.
        to: String,
        /// Textures only: the rectangle copied; default everything.
        #[serde(default)]
        region: Option<RectDecl>,
    },
}

/// How many workgroups a compute pass runs.
#[derive(Debug, Clone, Deserialize)]
pub enum DispatchDecl {
    /// Workgroup counts.
    Groups(Expr, Expr, Expr),
    /// Thread counts, divided (rounding up) by the entry point's reflected workgroup size.
    Threads(Expr, Expr, Expr),
    /// Arguments read from a buffer at a byte offset.
    Indirect(String, Expr),
}

/// How a colour attachment starts.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub enum ColorLoad {
    /// Keep previous contents.
    Load,
    /// Clear to RGBA.
    Clear(f64, f64, f64, f64),
}

/// How a depth attachment starts.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub enum DepthLoad {
    /// Keep previous contents.
    Load,
    /// Clear to a depth value.
    Clear(f64),
}

/// Whether a depth attachment is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub enum DepthWrite {
    /// Depth test only.
    ReadOnly,
    /// Depth test and write.
    ReadWrite,
}

/// A typed access of a pass to a resource or uniform block. Texture accesses may end with a
/// [`ViewDecl`]: `StorageWrite("pyramid", (mip: "l", binding: "coarser"))`.
#[derive(Debug, Clone)]
pub enum UseDecl {
    /// Texture read through `textureLoad` / comparison or non-filtering sampling.
    Sampled(String, Option<ViewDecl>),
    /// Texture read through a filtering sampler (needs a filterable format).
    Filtered(String, Option<ViewDecl>),
    /// Read-only storage texture or buffer.
    StorageRead(String, Option<ViewDecl>),
    /// Write-only storage texture or buffer.
    StorageWrite(String, Option<ViewDecl>),
    /// Read-write storage texture or buffer.
    StorageReadWrite(String, Option<ViewDecl>),
    /// Colour attachment.
    Color(String, ColorLoad, Option<ViewDecl>),
    /// Depth-stencil attachment.
    Depth(String, DepthLoad, DepthWrite, Option<ViewDecl>),
    /// Uniform block registered by the host under this name.
    Uniform(String),
}

impl UseDecl {
    /// The resource or uniform block's name and the view, if one was written.
    pub fn target(&self) -> (&str, Option<&ViewDecl>) {
        match self {
            UseDecl::Sampled(n, v)
            | UseDecl::Filtered(n, v)
            | UseDecl::StorageRead(n, v)
            | UseDecl::StorageWrite(n, v)
            | UseDecl::StorageReadWrite(n, v)
            | UseDecl::Color(n, _, v)
            | UseDecl::Depth(n, _, _, v) => (n, v.as_ref()),
            UseDecl::Uniform(n) => (n, None),
        }
    }
}

/// The part of a texture one access sees, and the WGSL global it binds to when that is not
/// the texture's name (two views of one texture in one pass need two names).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViewDecl {
    /// First mip level; 0 by default.
    #[serde(default)]
    pub mip: Option<Expr>,
    /// Mip levels seen: 1 when `mip` is written or for storage and attachments, otherwise
    /// every level from `mip` on.
    #[serde(default)]
    pub mips: Option<Expr>,
    /// First array layer (2D textures); 0 by default.
    #[serde(default)]
    pub layer: Option<Expr>,
    /// Array layers seen: 1 when `layer` is written or for attachments, otherwise every
    /// layer from `layer` on.
    #[serde(default)]
    pub layers: Option<Expr>,
    /// The WGSL global the view binds to; the texture's name by default.
    #[serde(default)]
    pub binding: Option<String>,
}

/// The access names as RON spells them, for the deserializer.
#[derive(Deserialize)]
#[serde(variant_identifier)]
enum UseTag {
    Sampled,
    Filtered,
    StorageRead,
    StorageWrite,
    StorageReadWrite,
    Color,
    Depth,
    Uniform,
}

const USE_TAGS: &[&str] = &[
    "Sampled",
    "Filtered",
    "StorageRead",
    "StorageWrite",
    "StorageReadWrite",
    "Color",
    "Depth",
    "Uniform",
];

impl<'de> Deserialize<'de> for UseDecl {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_enum("UseDecl", USE_TAGS, UseVisitor)
    }
}

struct UseVisitor;

impl<'de> de::Visitor<'de> for UseVisitor {
    type Value = UseDecl;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("an access such as Sampled(\"name\") or StorageWrite(\"name\", (mip: 1))")
    }
    fn visit_enum<A: de::EnumAccess<'de>>(self, data: A) -> Result<UseDecl, A::Error> {
        use de::VariantAccess;
        let (tag, variant): (UseTag, _) = data.variant()?;
        // Payload lengths with the optional view: the name, the fixed arguments, the view.
        let most = match tag {
            UseTag::Uniform => 1,
            UseTag::Color => 3,
            UseTag::Depth => 4,
            _ => 2,
        };
        variant.tuple_variant(most, PayloadVisitor(tag))
    }
}

struct PayloadVisitor(UseTag);

impl<'de> de::Visitor<'de> for PayloadVisitor {
    type Value = UseDecl;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(match self.0 {
            UseTag::Uniform => "a uniform block's name",
            UseTag::Color => "a texture name, its load and an optional view",
            UseTag::Depth => "a texture name, its load, its write and an optional view",
            _ => "a resource name and an optional view",
        })
    }
    fn visit_seq<S: de::SeqAccess<'de>>(self, mut seq: S) -> Result<UseDecl, S::Error> {
        let name: String = seq
            .next_element()?
            .ok_or_else(|| de::Error::invalid_length(0, &self))?;
        let decl = match self.0 {
            UseTag::Uniform => UseDecl::Uniform(name),
            UseTag::Color => {
                let load = required(seq.next_element()?, 1, &self)?;
                UseDecl::Color(name, load, seq.next_element()?)
            }
            UseTag::Depth => {
                let load = required(seq.next_element()?, 1, &self)?;
                let write = required(seq.next_element()?, 2, &self)?;
                UseDecl::Depth(name, load, write, seq.next_element()?)
            }
            UseTag::Sampled => UseDecl::Sampled(name, seq.next_element()?),
            UseTag::Filtered => UseDecl::Filtered(name, seq.next_element()?),
            UseTag::StorageRead => UseDecl::StorageRead(name, seq.next_element()?),
            UseTag::StorageWrite => UseDecl::StorageWrite(name, seq.next_element()?),
            UseTag::StorageReadWrite => UseDecl::StorageReadWrite(name, seq.next_element()?),
        };
        if seq.next_element::<de::IgnoredAny>()?.is_some() {
            return Err(de::Error::custom(match self.0 {
                UseTag::Uniform => "a uniform block takes only its name (it has no mips or layers)",
                _ => "too many arguments: the view, if any, comes last",
            }));
        }
        Ok(decl)
    }
}

/// A payload element that must be there, or an error naming how many came.
fn required<T, E: de::Error>(v: Option<T>, at: usize, expected: &PayloadVisitor) -> Result<T, E> {
    v.ok_or_else(|| E::invalid_length(at, expected))
}
