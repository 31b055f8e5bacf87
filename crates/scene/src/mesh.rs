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
}

impl Mesh {
    /// Triangles in the mesh.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }
}

/// A surface's look: linear diffuse albedo and emitted radiance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Diffuse albedo, RGB in [0, 1].
    pub base_color: [f32; 3],
    /// Emitted radiance, RGB, added to the shaded surface.
    pub emissive: [f32; 3],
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
}

/// Per-instance data a vertex and fragment shader read by `@builtin(instance_index)`:
/// std430 layout, 144 bytes.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct InstanceGpu {
    /// Local to world, column-major.
    pub world: [[f32; 4]; 4],
    /// The inverse transpose of the world matrix's upper 3x3, as three columns (w unused).
    pub normal_world: [[f32; 4]; 3],
    /// Albedo RGB, 1.
    pub base_color: [f32; 4],
    /// Emitted radiance RGB, 0.
    pub emissive: [f32; 4],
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
}

/// Every mesh's vertices and indices in one array each, a draw per instance and the
/// per-instance array.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Flattened {
    /// Positions of every mesh, mesh after mesh.
    pub positions: Vec<[f32; 3]>,
    /// Normals, one per position.
    pub normals: Vec<[f32; 3]>,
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

    /// Moves `other`'s meshes, materials and instances after this set's, renumbering its
    /// instances' mesh and material indices.
    pub fn append(&mut self, other: MeshSet) {
        let (meshes, materials) = (self.meshes.len(), self.materials.len());
        self.meshes.extend(other.meshes);
        self.materials.extend(other.materials);
        self.instances
            .extend(other.instances.into_iter().map(|i| Instance {
                mesh: i.mesh + meshes,
                material: i.material + materials,
                ..i
            }));
    }

    /// The arrays a rasteriser uploads.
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
            out.indices.extend_from_slice(&mesh.indices);
        }
        for (i, instance) in self.instances.iter().enumerate() {
            let (first_index, index_count, base_vertex) = ranges[instance.mesh];
            out.draws.push(InstanceDraw {
                first_index,
                index_count,
                base_vertex,
                instance: i as u32,
                casts_shadows: instance.casts_shadows,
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
    InstanceGpu {
        world: Mat4::to_cols_array_2d(&world),
        normal_world: [
            column(normal.x_axis),
            column(normal.y_axis),
            column(normal.z_axis),
        ],
        base_color: [r, g, b, 1.0],
        emissive: [er, eg, eb, 0.0],
    }
}
