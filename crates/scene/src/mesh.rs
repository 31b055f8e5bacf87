//! Triangle meshes a rasteriser draws: meshes in local space, materials, and instances placing
//! a mesh in the world with a material; flattened into one vertex and index array with a draw
//! per instance and a per-instance storage array for the GPU.

use bytemuck::{Pod, Zeroable};
use glam::{DMat4, DVec3, Mat3, Mat4};

/// One triangle mesh in its own space.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Mesh {
    /// A name for errors and debugging (the glTF mesh name, or the primitive's kind).
    pub name: String,
    /// Vertex positions.
    pub positions: Vec<[f32; 3]>,
    /// Unit vertex normals, one per position.
    pub normals: Vec<[f32; 3]>,
    /// Counter-clockwise triangles (seen from outside), three indices each.
    pub indices: Vec<u32>,
    /// Base-colour texture coordinates, one per position, or none (the texture is not read:
    /// every vertex samples (0, 0)).
    pub texcoords: Vec<[f32; 2]>,
}

impl Mesh {
    /// Triangles in the mesh.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }
}

/// How a material's alpha (factor alpha x texel alpha) covers what is behind it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum AlphaMode {
    /// Alpha is ignored: the surface is solid.
    #[default]
    Opaque,
    /// The surface exists where alpha >= the cutoff, in the camera pass and the shadow map.
    Mask(f32),
    /// Blended over the opaque surfaces after them, writing no depth and casting no shadow.
    Blend,
}

/// A surface's look: linear diffuse albedo (times a texture), coverage and emitted radiance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Diffuse albedo, RGB in [0, 1]; multiplied by the texture's texel.
    pub base_color: [f32; 3],
    /// Emitted radiance, RGB, added to the shaded surface.
    pub emissive: [f32; 3],
    /// Alpha in [0, 1], multiplied by the texture's alpha (read by [`AlphaMode`]).
    pub alpha: f32,
    /// How alpha covers.
    pub alpha_mode: AlphaMode,
    /// Index into [`MeshSet::textures`] of the base-colour texture, if any.
    pub texture: Option<usize>,
}

impl Default for Material {
    /// White, opaque, not emissive, untextured.
    fn default() -> Self {
        Material {
            base_color: [1.0; 3],
            emissive: [0.0; 3],
            alpha: 1.0,
            alpha_mode: AlphaMode::Opaque,
            texture: None,
        }
    }
}

/// A base-colour image: 8-bit sRGB RGBA texels, row after row from the top left.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Texture {
    /// The image's name (the glTF image's name, or `image i`).
    pub name: String,
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// `width x height` RGBA texels, sRGB-encoded colour, linear alpha.
    pub rgba: Vec<u8>,
}

/// A mesh placed in the world.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Instance {
    /// Index into [`MeshSet::meshes`].
    pub mesh: usize,
    /// Index into [`MeshSet::materials`].
    pub material: usize,
    /// Local to world.
    pub world: DMat4,
    /// It is drawn into the shadow map.
    pub casts_shadows: bool,
}

/// Every mesh, material and instance of a scene.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MeshSet {
    /// Meshes.
    pub meshes: Vec<Mesh>,
    /// Materials.
    pub materials: Vec<Material>,
    /// Instances.
    pub instances: Vec<Instance>,
    /// Base-colour textures the materials name.
    pub textures: Vec<Texture>,
}

/// Per-instance data a vertex and fragment shader read by `@builtin(instance_index)`:
/// std430 layout, 160 bytes.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct InstanceGpu {
    /// Local to world, column-major.
    pub world: [[f32; 4]; 4],
    /// The inverse transpose of the world matrix's upper 3x3, as three columns (w unused).
    pub normal_world: [[f32; 4]; 3],
    /// Albedo RGB, alpha (each multiplied by the texel).
    pub base_color: [f32; 4],
    /// Emitted radiance RGB, 0.
    pub emissive: [f32; 4],
    /// Texture layer (0: the white layer), alpha cutoff (0 unless masked: nothing is cut),
    /// 1 when blended else 0, 0.
    pub surface: [f32; 4],
}

/// One instance's draw in the flattened arrays.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InstanceDraw {
    /// First index in [`Flattened::indices`].
    pub first_index: u32,
    /// Index count.
    pub index_count: u32,
    /// Added to each index: the mesh's first vertex.
    pub base_vertex: i32,
    /// The instance's index in [`Flattened::instances`].
    pub instance: u32,
    /// Drawn into the shadow map.
    pub casts_shadows: bool,
    /// Alpha blended over the opaque surfaces ([`AlphaMode::Blend`]), after them.
    pub blended: bool,
    /// Cut where alpha is below a cutoff ([`AlphaMode::Mask`]): its fragments need the
    /// texture, which solid draws skip.
    pub masked: bool,
}

/// Every mesh's vertices and indices in one array each, a draw per instance and the
/// per-instance array.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Flattened {
    /// Positions of every mesh, mesh after mesh.
    pub positions: Vec<[f32; 3]>,
    /// Normals, one per position.
    pub normals: Vec<[f32; 3]>,
    /// Texture coordinates, one per position ((0, 0) for meshes without).
    pub texcoords: Vec<[f32; 2]>,
    /// Indices of every mesh, each relative to its mesh's first vertex.
    pub indices: Vec<u32>,
    /// One draw per instance.
    pub draws: Vec<InstanceDraw>,
    /// Per-instance shader data, in draw order.
    pub instances: Vec<InstanceGpu>,
}

impl MeshSet {
    /// Triangles drawn: each instance's mesh's triangles.
    pub fn triangle_count(&self) -> usize {
        self.instances
            .iter()
            .map(|i| self.meshes[i.mesh].triangle_count())
            .sum()
    }

    /// World-space bounds (min, max) of every instance's vertices; `None` without instances.
    pub fn bounds(&self) -> Option<(DVec3, DVec3)> {
        let mut bounds: Option<(DVec3, DVec3)> = None;
        for instance in &self.instances {
            for p in &self.meshes[instance.mesh].positions {
                let w = instance
                    .world
                    .transform_point3(DVec3::from(p.map(f64::from)));
                bounds = Some(match bounds {
                    Some((lo, hi)) => (lo.min(w), hi.max(w)),
                    None => (w, w),
                });
            }
        }
        bounds
    }

    /// Moves `other`'s meshes, materials, textures and instances after this set's,
    /// renumbering its instances' mesh and material indices and its materials' textures.
    pub fn append(&mut self, other: MeshSet) {
        let (meshes, materials) = (self.meshes.len(), self.materials.len());
        let textures = self.textures.len();
        self.meshes.extend(other.meshes);
        self.materials
            .extend(other.materials.into_iter().map(|m| Material {
                texture: m.texture.map(|t| t + textures),
                ..m
            }));
        self.textures.extend(other.textures);
        self.instances
            .extend(other.instances.into_iter().map(|i| Instance {
                mesh: i.mesh + meshes,
                material: i.material + materials,
                ..i
            }));
    }

    /// The arrays a rasteriser uploads: opaque and masked instances' draws first, then the
    /// blended ones (which cast no shadow).
    pub fn flatten(&self) -> Flattened {
        let mut out = Flattened::default();
        let mut ranges = Vec::with_capacity(self.meshes.len());
        for mesh in &self.meshes {
            ranges.push((
                out.indices.len() as u32,
                mesh.indices.len() as u32,
                out.positions.len() as i32,
            ));
            out.positions.extend_from_slice(&mesh.positions);
            out.normals.extend_from_slice(&mesh.normals);
            if mesh.texcoords.len() == mesh.positions.len() {
                out.texcoords.extend_from_slice(&mesh.texcoords);
            } else {
                out.texcoords.resize(out.positions.len(), [0.0; 2]);
            }
            out.indices.extend_from_slice(&mesh.indices);
        }
        let blended = |i: &Instance| self.materials[i.material].alpha_mode == AlphaMode::Blend;
        let masked =
            |i: &Instance| matches!(self.materials[i.material].alpha_mode, AlphaMode::Mask(_));
        let order = self
            .instances
            .iter()
            .filter(|i| !blended(i))
            .chain(self.instances.iter().filter(|i| blended(i)));
        for (i, instance) in order.enumerate() {
            let (first_index, index_count, base_vertex) = ranges[instance.mesh];
            let blend = blended(instance);
            out.draws.push(InstanceDraw {
                first_index,
                index_count,
                base_vertex,
                instance: i as u32,
                casts_shadows: instance.casts_shadows && !blend,
                blended: blend,
                masked: masked(instance),
            });
            out.instances
                .push(instance_gpu(instance, &self.materials[instance.material]));
        }
        out
    }
}

fn instance_gpu(instance: &Instance, material: &Material) -> InstanceGpu {
    let world = instance.world.as_mat4();
    let normal = Mat3::from_mat4(world).inverse().transpose();
    let column = |v: glam::Vec3| [v.x, v.y, v.z, 0.0];
    let [r, g, b] = material.base_color;
    let [er, eg, eb] = material.emissive;
    let layer = material.texture.map_or(0.0, |t| (t + 1) as f32);
    let (cutoff, blend) = match material.alpha_mode {
        AlphaMode::Opaque => (0.0, 0.0),
        AlphaMode::Mask(c) => (c, 0.0),
        AlphaMode::Blend => (0.0, 1.0),
    };
    InstanceGpu {
        world: Mat4::to_cols_array_2d(&world),
        normal_world: [
            column(normal.x_axis),
            column(normal.y_axis),
            column(normal.z_axis),
        ],
        base_color: [r, g, b, material.alpha],
        emissive: [er, eg, eb, 0.0],
        surface: [layer, cutoff, blend, 0.0],
    }
}
