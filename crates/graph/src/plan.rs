//! The compiled plan: plain data the executor realises, indexed by newtype ids.

use std::collections::BTreeMap;
use std::path::PathBuf;

pub use epigraph_source::Location;
pub use wgpu_types::{BufferUsages, Features, TextureDimension, TextureFormat, TextureUsages};

/// Index into [`Plan::resources`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct ResourceId(pub u32);

/// Declaration index of a pass (after subgraph flattening), stable across culling.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct PassId(pub u32);

/// Everything the executor needs to allocate and record one frame.
#[derive(Debug, Clone)]
pub struct Plan {
    /// Final parameter values after defaults, profile and overrides.
    pub params: BTreeMap<String, f64>,
    /// wgpu features the graph declared (and so the device must have).
    pub features: Features,
    /// The uniform blocks live passes bind, sorted: what the host must fill
    /// ([`UniformRef::block`]).
    pub uniforms: Vec<String>,
    /// Every declared geometry, in declaration order (`Draw` passes index it).
    pub geometry: Vec<GeometryLayout>,
    /// Every declared resource after flattening; culled-only ones have no lifetime.
    pub resources: Vec<Resource>,
    /// Live passes in execution order.
    pub passes: Vec<Pass>,
    /// Passes removed by culling or by a false `enabled_if`, with the reason.
    pub culled: Vec<CulledPass>,
    /// Physical textures; several virtual textures may share one.
    pub texture_slots: Vec<TextureSlot>,
    /// The one buffer arena transient buffers are sub-allocated from.
    pub arena: Arena,
    /// Byte figures.
    pub memory: MemoryReport,
}

impl Plan {
    /// The resource with this full name (`scatter/coordinates`), if the graph declares one.
    pub fn resource(&self, name: &str) -> Option<&Resource> {
        self.resources.iter().find(|r| r.name == name)
    }

    /// Bytes of the resources alive during each pass, in pass order, each over its own
    /// lifetime (imports and unused resources left out): the live-memory curve of the frame.
    pub fn live_bytes_per_pass(&self) -> Vec<u64> {
        (0..self.passes.len())
            .map(|i| {
                self.resources
                    .iter()
                    .filter(|r| !matches!(r.placement, Placement::Imported | Placement::Unused))
                    .filter(|r| r.lifetime.is_some_and(|l| l.first <= i && i <= l.last))
                    .map(|r| r.bytes)
                    .sum()
            })
            .collect()
    }
}

/// Who owns a resource's memory and whether it may be aliased.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// Lives between its first and last use inside the frame; may be aliased.
    Transient,
    /// Provided by the host; never aliased, never allocated by the plan.
    Import,
    /// Handed back to the host; never aliased.
    Export,
    /// Kept across frames; never aliased.
    History,
}

/// A resource's descriptor.
#[derive(Debug, Clone, PartialEq)]
pub enum ResourceDesc {
    /// A texture.
    Texture(TextureDesc),
    /// A buffer.
    Buffer(BufferDesc),
}

/// A texture's descriptor with usage derived from every access.
#[derive(Debug, Clone, PartialEq)]
pub struct TextureDesc {
    /// Texel format.
    pub format: TextureFormat,
    /// 2D or 3D.
    pub dimension: TextureDimension,
    /// Width, height, depth or array layers.
    pub size: [u32; 3],
    /// Mip level count.
    pub mip_level_count: u32,
    /// Union of the usages its accesses need.
    pub usage: TextureUsages,
}

/// A buffer's descriptor with usage derived from every access.
#[derive(Debug, Clone, PartialEq)]
pub struct BufferDesc {
    /// Size in bytes.
    pub size: u64,
    /// Union of the usages its accesses need.
    pub usage: BufferUsages,
}

/// First and last use, as indices into [`Plan::passes`] (inclusive).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Lifetime {
    /// Index of the first live pass that touches the resource.
    pub first: usize,
    /// Index of the last live pass that touches the resource.
    pub last: usize,
}

/// Where a resource's memory comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Placement {
    /// No live pass touches it.
    Unused,
    /// The host binds it.
    Imported,
    /// Physical texture `Plan::texture_slots[slot]`.
    TextureSlot(usize),
    /// Byte offset into the buffer arena.
    Arena(u64),
}

/// One resource after flattening.
#[derive(Debug, Clone)]
pub struct Resource {
    /// Its id (its index in `Plan::resources`).
    pub id: ResourceId,
    /// Full name, subgraph prefixes included (`scatter/coordinates`).
    pub name: String,
    /// Where it was declared.
    pub origin: Location,
    /// Ownership and aliasing rule.
    pub role: Role,
    /// Descriptor.
    pub desc: ResourceDesc,
    /// Live range over the pass order, `None` if unused.
    pub lifetime: Option<Lifetime>,
    /// Exact bytes: block size x extent x layers, summed over mips.
    pub bytes: u64,
    /// Physical placement.
    pub placement: Placement,
}

/// A physical texture shared by compatible virtual textures with disjoint lifetimes.
#[derive(Debug, Clone)]
pub struct TextureSlot {
    /// Descriptor; `usage` is the union over the virtual textures it serves.
    pub desc: TextureDesc,
    /// The virtual textures it serves, in order of first use.
    pub residents: Vec<ResourceId>,
    /// Bytes of the physical texture.
    pub bytes: u64,
}

/// The buffer arena.
#[derive(Debug, Clone)]
pub struct Arena {
    /// Total size in bytes (0 when no transient buffer exists).
    pub size: u64,
    /// Alignment of every sub-allocation.
    pub alignment: u64,
    /// Union of the usages of its residents.
    pub usage: BufferUsages,
}

/// How a colour or depth attachment starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LoadOp {
    /// Keep previous contents.
    Load,
    /// Clear to these values (depth uses the first).
    Clear([f64; 4]),
}

/// The typed access of a pass to a resource.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Access {
    /// Texture binding, non-filtering or comparison sampling or `textureLoad`.
    Sampled,
    /// Texture binding read through a filtering sampler.
    Filtered,
    /// Read-only storage binding.
    StorageRead,
    /// Write-only storage binding.
    StorageWrite,
    /// Read-write storage binding.
    StorageReadWrite,
    /// Colour attachment; `store` is false when nothing reads it afterwards.
    Color {
        /// Initial contents.
        load: LoadOp,
        /// Whether the result is stored.
        store: bool,
    },
    /// Depth attachment.
    Depth {
        /// Initial contents.
        load: LoadOp,
        /// Depth writes enabled.
        write: bool,
        /// Whether the result is stored.
        store: bool,
    },
    /// Indirect dispatch arguments.
    Indirect,
    /// Copy source.
    CopySrc,
    /// Copy destination.
    CopyDst,
    /// Copy destination of a region: the rest keeps its contents, so it reads them too.
    CopyDstRegion,
}

impl Access {
    /// The RON spelling of the access (`"Sampled"`, `"Color"`); implicit accesses read
    /// `"Indirect"`, `"copy source"`, `"copy destination"`.
    pub fn ron_name(&self) -> &'static str {
        match self {
            Access::Sampled => "Sampled",
            Access::Filtered => "Filtered",
            Access::StorageRead => "StorageRead",
            Access::StorageWrite => "StorageWrite",
            Access::StorageReadWrite => "StorageReadWrite",
            Access::Color { .. } => "Color",
            Access::Depth { .. } => "Depth",
            Access::Indirect => "Indirect",
            Access::CopySrc => "copy source",
            Access::CopyDst | Access::CopyDstRegion => "copy destination",
        }
    }

    /// Whether the access may modify the resource.
    pub fn writes(&self) -> bool {
        match self {
            Access::StorageWrite | Access::StorageReadWrite | Access::Color { .. } => true,
            Access::Depth { write, .. } => *write,
            Access::CopyDst | Access::CopyDstRegion => true,
            _ => false,
        }
    }
    /// Whether the access observes earlier contents.
    pub fn reads(&self) -> bool {
        match self {
            Access::Sampled
            | Access::Filtered
            | Access::StorageRead
            | Access::StorageReadWrite
            | Access::Indirect
            | Access::CopySrc
            | Access::CopyDstRegion => true,
            Access::Color { load, .. } | Access::Depth { load, .. } => *load == LoadOp::Load,
            _ => false,
        }
    }
}

/// One access in a live pass.
#[derive(Debug, Clone)]
pub struct Use {
    /// The resource.
    pub resource: ResourceId,
    /// How it is used.
    pub access: Access,
    /// The WGSL global that binds to it: the name as written in the pass's own graph file, or
    /// its view's `binding`.
    pub local_name: String,
    /// The mips and layers it sees when its graph file names them; otherwise the access's
    /// default (every mip and layer for sampling, mip 0 for storage and attachments).
    pub view: Option<Subresource>,
    /// Where the access was written.
    pub origin: Location,
}

impl Use {
    /// Whether the access writes only part of texture `desc` (some of its mips or layers), so
    /// that the rest keeps what earlier passes wrote there.
    pub fn writes_part(&self, desc: &ResourceDesc) -> bool {
        let ResourceDesc::Texture(t) = desc else {
            return false;
        };
        let layers = match t.dimension {
            TextureDimension::D3 => 1,
            _ => t.size[2],
        };
        let written = match (self.view, self.access) {
            (_, a) if !a.writes() => return false,
            (Some(v), _) => (v.mips, v.layers),
            (None, Access::Color { .. } | Access::Depth { .. }) => (1, 1),
            (None, Access::StorageWrite | Access::StorageReadWrite) => (1, layers),
            (None, _) => return false,
        };
        written != (t.mip_level_count, layers)
    }
}

/// A range of mips and array layers of one texture.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Subresource {
    /// First mip level.
    pub base_mip: u32,
    /// Mip levels.
    pub mips: u32,
    /// First array layer.
    pub base_layer: u32,
    /// Array layers.
    pub layers: u32,
}

impl Subresource {
    /// Whether the two ranges share a mip of a layer.
    pub fn overlaps(&self, other: &Subresource) -> bool {
        let meet = |a: u32, n: u32, b: u32, m: u32| a < b + m && b < a + n;
        meet(self.base_mip, self.mips, other.base_mip, other.mips)
            && meet(self.base_layer, self.layers, other.base_layer, other.layers)
    }
}

/// An expression of the graph file as written, and where.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Written {
    /// The text.
    pub text: String,
    /// Where its first character is.
    pub at: Location,
}

/// A resolved compute dispatch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dispatch {
    /// Workgroup counts.
    Groups([u32; 3]),
    /// Thread counts; the executor divides by the reflected workgroup size.
    Threads([u32; 3]),
    /// Indirect arguments at a byte offset of a buffer.
    Indirect {
        /// The argument buffer.
        buffer: ResourceId,
        /// Byte offset.
        offset: u64,
    },
}

/// What a pass records.
#[derive(Debug, Clone, PartialEq)]
pub enum PassKind {
    /// Compute dispatch.
    Compute(Dispatch),
    /// Full-screen triangle.
    Fullscreen,
    /// General draw.
    Render {
        /// Vertex count.
        vertices: u32,
        /// Instance count.
        instances: u32,
    },
    /// Draws of host geometry.
    Draw(Box<DrawPass>),
    /// Whole-resource copy, or of a texture rectangle to the same place.
    Copy {
        /// Source.
        from: ResourceId,
        /// Destination.
        to: ResourceId,
        /// The rectangle of mip 0, layer 0 (textures); `None` copies everything.
        region: Option<Rect>,
    },
}

/// A geometry's vertex layout as the graph declares it: the host registers buffers that match.
#[derive(Debug, Clone, PartialEq)]
pub struct GeometryLayout {
    /// The name the host registers it under.
    pub name: String,
    /// One vertex buffer per attribute, in declaration order.
    pub attributes: Vec<VertexAttribute>,
    /// Index format of indexed draws.
    pub index: Option<wgpu_types::IndexFormat>,
    /// Where it was declared.
    pub origin: Location,
}

/// One vertex attribute of a geometry.
#[derive(Debug, Clone, PartialEq)]
pub struct VertexAttribute {
    /// The vertex shader input that reads it.
    pub name: String,
    /// Its format.
    pub format: wgpu_types::VertexFormat,
    /// Where it was declared.
    pub origin: Location,
}

/// A resolved `Draw` pass: which geometry, which of its draws, and the fixed-function state.
#[derive(Debug, Clone, PartialEq)]
pub struct DrawPass {
    /// Index into [`Plan::geometry`].
    pub geometry: usize,
    /// Only draws tagged so; all when `None`.
    pub only: Option<String>,
    /// Primitive assembly.
    pub topology: wgpu_types::PrimitiveTopology,
    /// Faces discarded.
    pub cull: Option<wgpu_types::Face>,
    /// Front-face winding.
    pub front_face: wgpu_types::FrontFace,
    /// Constant depth bias.
    pub depth_bias: i32,
    /// Slope-scaled depth bias.
    pub slope_bias: f32,
    /// Colour blending of every colour target; `None` overwrites.
    pub blend: Option<wgpu_types::BlendState>,
}

/// A rectangle of texels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rect {
    /// Left edge.
    pub x: u32,
    /// Top edge.
    pub y: u32,
    /// Width.
    pub width: u32,
    /// Height.
    pub height: u32,
}

/// The value of a pipeline-overridable constant (WGSL `override`) of a pass's shader.
#[derive(Debug, Clone, PartialEq)]
pub struct Constant {
    /// The WGSL name.
    pub name: String,
    /// Its value (WGSL converts it to the declared scalar type).
    pub value: f64,
    /// Where it was set.
    pub origin: Location,
}

/// A shader entry of a pass.
#[derive(Debug, Clone, PartialEq)]
pub struct ShaderRef {
    /// WGSL file relative to the shader root.
    pub path: PathBuf,
    /// Compute or fragment entry point.
    pub entry: String,
    /// Vertex entry point of a `Render` pass.
    pub vertex_entry: Option<String>,
    /// Preprocessor defines (name, value), sorted by name: which permutation of the file.
    pub defines: Vec<(String, f64)>,
}

/// A uniform block a pass binds.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UniformRef {
    /// The WGSL global it binds to: the block's name as the pass's own graph file writes it.
    pub binding: String,
    /// The block the host registers and fills: `binding`, unless a subgraph's `uniforms`
    /// maps it to another (`light` -> `light3`).
    pub block: String,
}

/// Serialises as its block name, the name the host fills (`epigraph plan --json`).
impl serde::Serialize for UniformRef {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.block)
    }
}

/// A live pass.
#[derive(Debug, Clone)]
pub struct Pass {
    /// Declaration index.
    pub id: PassId,
    /// Full name (debug label).
    pub name: String,
    /// Where it was declared.
    pub origin: Location,
    /// What it records.
    pub kind: PassKind,
    /// Its shader, `None` for copies.
    pub shader: Option<ShaderRef>,
    /// Resource accesses in declaration order.
    pub uses: Vec<Use>,
    /// Uniform blocks it binds: each WGSL global and the host block behind it.
    pub uniforms: Vec<UniformRef>,
    /// Colour blending of every colour target of a `Render` pass (a `Draw` pass's is
    /// [`DrawPass::blend`]); `None` overwrites.
    pub blend: Option<wgpu_types::BlendState>,
    /// Draws only: the attachment rectangle drawn to, `None` for all of it.
    pub viewport: Option<Rect>,
    /// Pipeline-overridable constants, sorted by name.
    pub constants: Vec<Constant>,
    /// The stage it belongs to, as its `stage` field names it, for per-stage timing.
    pub stage: Option<String>,
    /// A direct compute dispatch's x, y and z as written, for what only the shader's
    /// workgroup size decides (empty for other passes).
    pub dispatch_at: Vec<Written>,
    /// It writes only history resources and reads only what earlier cached passes wrote, so
    /// its output depends on uniform blocks alone: the executor runs it again only when its
    /// blocks' bytes change, when a cached pass it reads ran, and after a rebuild.
    pub cached: bool,
}

/// Why a pass is not in the plan.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CullReason {
    /// Its `enabled_if` evaluated to zero.
    Disabled {
        /// The condition as written.
        condition: String,
    },
    /// No export or history resource depends on what it writes.
    NoConsumer,
}

/// A pass that was removed.
#[derive(Debug, Clone)]
pub struct CulledPass {
    /// Declaration index.
    pub id: PassId,
    /// Full name.
    pub name: String,
    /// Why.
    pub reason: CullReason,
}

/// The memory figures of a plan, in bytes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct MemoryReport {
    /// Sum of every live non-imported resource, each on its own.
    pub requested_bytes: u64,
    /// What the allocation creates: texture slots plus the buffer arena plus dedicated resources.
    pub allocated_bytes: u64,
    /// Maximum over the pass order of the bytes of resources alive at that pass.
    pub peak_live_bytes: u64,
    /// Bytes of imported resources (owned by the host, not counted above).
    pub imported_bytes: u64,
}
