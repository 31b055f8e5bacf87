//! The device limits a plan must fit, and an optional budget for everything it allocates.

/// What the device allows; the compiler reports every figure over one of these at the
/// expression that produced it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Largest width or height of a 2D texture, in texels.
    pub max_texture_dimension_2d: u32,
    /// Largest width, height or depth of a 3D texture, in texels.
    pub max_texture_dimension_3d: u32,
    /// Most array layers of a 2D texture.
    pub max_texture_array_layers: u32,
    /// Most workgroups of one dispatch along each dimension.
    pub max_compute_workgroups_per_dimension: u32,
    /// Largest workgroup along x, y and z: a `Threads` dispatch needs at least its thread
    /// count over these in workgroups.
    pub max_compute_workgroup_size: [u32; 3],
    /// Largest range of one storage buffer binding, in bytes.
    pub max_storage_buffer_binding_size: u64,
    /// Largest range of one uniform buffer binding, in bytes.
    pub max_uniform_buffer_binding_size: u64,
    /// Largest buffer, in bytes (the transient buffer arena included).
    pub max_buffer_size: u64,
    /// The most bytes the plan may allocate in all (texture slots, arena, dedicated
    /// resources); `None` for no budget.
    pub budget_bytes: Option<u64>,
}

impl Default for Limits {
    /// wgpu's `Limits::default()`, which every adapter wgpu supports meets; no budget.
    fn default() -> Self {
        Limits::from(&wgpu_types::Limits::default())
    }
}

impl From<&wgpu_types::Limits> for Limits {
    /// A device's or adapter's limits, no budget.
    fn from(l: &wgpu_types::Limits) -> Self {
        Limits {
            max_texture_dimension_2d: l.max_texture_dimension_2d,
            max_texture_dimension_3d: l.max_texture_dimension_3d,
            max_texture_array_layers: l.max_texture_array_layers,
            max_compute_workgroups_per_dimension: l.max_compute_workgroups_per_dimension,
            max_compute_workgroup_size: [
                l.max_compute_workgroup_size_x,
                l.max_compute_workgroup_size_y,
                l.max_compute_workgroup_size_z,
            ],
            max_storage_buffer_binding_size: l.max_storage_buffer_binding_size,
            max_uniform_buffer_binding_size: l.max_uniform_buffer_binding_size,
            max_buffer_size: l.max_buffer_size,
            budget_bytes: None,
        }
    }
}

impl Limits {
    /// These limits with a budget on the bytes the plan allocates.
    pub fn with_budget(self, bytes: u64) -> Self {
        Limits {
            budget_bytes: Some(bytes),
            ..self
        }
    }
}
