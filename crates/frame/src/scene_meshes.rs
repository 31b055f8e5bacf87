//! The scene's meshes for the rasterised scene passes: the geometry `scene_meshes` (positions,
//! normals and texture coordinates, u32 indices, one draw per instance, tagged
//! `shadow_casters` when it casts shadows and `opaque` or `blended`), the `instances` storage buffer the shaders index
//! by instance and the `base_colors` texture array of the materials' textures.

use epigraph_graph::plan::PassKind;
use epigraph_graph::ParamSet;
use epigraph_resources::{DrawRange, ExecError, Executor, Geometry, Gpu};
use epigraph_scene::mesh::{AlphaMode, InstanceGpu, MeshSet};
use epigraph_scene::texture_layers::{layer_size, TextureLayers};
use epigraph_scene::Scene;
use wgpu::util::DeviceExt;

/// The geometry the rasterised scene passes draw.
pub const GEOMETRY: &str = "scene_meshes";

/// The per-instance storage buffer they read.
pub const INSTANCES: &str = "instances";

/// The texture array of base colours they sample.
pub const BASE_COLORS: &str = "base_colors";

/// The tag of draws that go into the shadow map.
pub const SHADOW_CASTERS: &str = "shadow_casters";

/// The shadow casters without an alpha cutoff: depth alone, no fragment work.
pub const SOLID_CASTERS: &str = "solid_casters";

/// The shadow casters with an alpha cutoff, drawn after the solid ones with the texture test.
pub const MASKED_CASTERS: &str = "masked_casters";

/// The tag of draws the camera pass draws first, writing depth (opaque and masked materials).
pub const OPAQUE: &str = "opaque";

/// The tag of draws blended over them afterwards, writing no depth (`BLEND` materials).
pub const BLENDED: &str = "blended";

/// Whether the scene brings meshes, which only the rasterised scene passes draw.
pub fn has_meshes(scene: &Scene) -> bool {
    !scene.meshes.instances.is_empty()
}

/// Bytes of the `instances` buffer for `scene`'s raster meshes, counted without building
/// them: its mesh instances and one per tessellated primitive (one record even without
/// instances: a buffer is never empty).
pub fn instance_bytes(scene: &Scene) -> u64 {
    let instances = scene.meshes.instances.len() + scene.primitives.len();
    (instances.max(1) * std::mem::size_of::<InstanceGpu>()) as u64
}

/// The parameters sizing the meshes' host buffers and texture: `instances.bytes`
/// ([`instance_bytes`]), `base_colors.size` and `base_colors.layers` (a white layer and one
/// per texture; only the scene's own meshes have textures), and `blended_meshes` (1 when an
/// instance's material is alpha blended, which enables the blend passes).
pub fn mesh_params(scene: &Scene) -> ParamSet {
    let set = &scene.meshes;
    let blended = set
        .instances
        .iter()
        .any(|i| set.materials[i.material].alpha_mode == AlphaMode::Blend);
    ParamSet::default()
        .with("blended_meshes", f64::from(u8::from(blended)))
        .with("instances.bytes", instance_bytes(scene) as f64)
        .with("base_colors.size", f64::from(layer_size(&scene.meshes)))
        .with(
            "base_colors.layers",
            (1 + scene.meshes.textures.len()) as f64,
        )
}

/// Whether some pass of the executor's plan draws the scene's meshes.
pub fn draws_meshes(ex: &Executor) -> bool {
    let plan = ex.plan();
    plan.passes.iter().any(|p| match &p.kind {
        PassKind::Draw(d) => plan.geometry[d.geometry].name == GEOMETRY,
        _ => false,
    })
}

/// Uploads `set` and registers it as the geometry and the instance buffer.
pub fn bind_meshes(ex: &mut Executor, gpu: &Gpu, set: &MeshSet) -> Result<(), ExecError> {
    let flat = set.flatten();
    let buffer = |label: &str, bytes: &[u8], usage: wgpu::BufferUsages| {
        gpu.device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: bytes,
                usage,
            })
    };
    // A buffer is never empty: a scene without meshes uploads one unused element each.
    let positions = if flat.positions.is_empty() {
        vec![[0.0f32; 3]]
    } else {
        flat.positions
    };
    let normals = if flat.normals.is_empty() {
        vec![[0.0f32, 1.0, 0.0]]
    } else {
        flat.normals
    };
    let texcoords = if flat.texcoords.is_empty() {
        vec![[0.0f32; 2]]
    } else {
        flat.texcoords
    };
    let indices = if flat.indices.is_empty() {
        vec![0u32]
    } else {
        flat.indices
    };
    let mut instances = flat.instances;
    if instances.is_empty() {
        instances.push(bytemuck::Zeroable::zeroed());
    }
    let vertex = wgpu::BufferUsages::VERTEX;
    let draws = flat
        .draws
        .iter()
        .map(|d| DrawRange {
            first: d.first_index,
            count: d.index_count,
            base_vertex: d.base_vertex,
            instances: d.instance..d.instance + 1,
            tags: [
                (d.casts_shadows, SHADOW_CASTERS),
                (d.casts_shadows && !d.masked, SOLID_CASTERS),
                (d.casts_shadows && d.masked, MASKED_CASTERS),
                (!d.blended, OPAQUE),
                (d.blended, BLENDED),
            ]
            .into_iter()
            .filter(|(on, _)| *on)
            .map(|(_, tag)| tag.to_owned())
            .collect(),
        })
        .collect();
    ex.set_geometry(
        GEOMETRY,
        Geometry {
            attributes: vec![
                (
                    "position".into(),
                    buffer("positions", bytemuck::cast_slice(&positions), vertex),
                ),
                (
                    "normal".into(),
                    buffer("normals", bytemuck::cast_slice(&normals), vertex),
                ),
                (
                    "texcoord".into(),
                    buffer("texcoords", bytemuck::cast_slice(&texcoords), vertex),
                ),
            ],
            index: Some(buffer(
                "indices",
                bytemuck::cast_slice(&indices),
                wgpu::BufferUsages::INDEX,
            )),
            draws,
        },
    )?;
    let storage = wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST;
    ex.import_buffer(
        INSTANCES,
        buffer(INSTANCES, bytemuck::cast_slice(&instances), storage),
    )?;
    ex.import_texture(BASE_COLORS, base_colors(gpu, &set.texture_layers()))
}

/// The layers as an sRGB texture array (decoded to linear when sampled).
fn base_colors(gpu: &Gpu, layers: &TextureLayers) -> wgpu::Texture {
    gpu.device.create_texture_with_data(
        &gpu.queue,
        &wgpu::TextureDescriptor {
            label: Some(BASE_COLORS),
            size: wgpu::Extent3d {
                width: layers.size,
                height: layers.size,
                depth_or_array_layers: layers.layers,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba8UnormSrgb,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        },
        wgpu::util::TextureDataOrder::LayerMajor,
        &layers.rgba,
    )
}
