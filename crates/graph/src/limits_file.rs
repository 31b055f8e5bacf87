//! Limits by name or from a RON file, to plan against a device other than the one at hand:
//! `default` (wgpu's defaults, which WebGPU also guarantees), `downlevel` and `webgl2`
//! (wgpu's lower sets), or a file naming a base and the fields that differ from it.

use crate::error::{Errors, GraphError};
use crate::limits::Limits;
use crate::source::{load_ron, PathSeg};
use serde::Deserialize;
use std::path::Path;

/// A limits file: `(base: "downlevel", max_texture_dimension_2d: 4096, budget_bytes: ...)`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LimitsFile {
    base: Option<String>,
    max_texture_dimension_2d: Option<u32>,
    max_texture_dimension_3d: Option<u32>,
    max_texture_array_layers: Option<u32>,
    max_compute_workgroups_per_dimension: Option<u32>,
    max_compute_workgroup_size: Option<[u32; 3]>,
    max_storage_buffer_binding_size: Option<u64>,
    max_uniform_buffer_binding_size: Option<u64>,
    max_buffer_size: Option<u64>,
    budget_bytes: Option<u64>,
}

/// The names [`Limits::named`] knows.
pub const LIMIT_SETS: [&str; 3] = ["default", "downlevel", "webgl2"];

impl Limits {
    /// One of wgpu's limit sets by name ([`LIMIT_SETS`]), no budget.
    pub fn named(name: &str) -> Option<Limits> {
        let set = match name {
            "default" => wgpu_types::Limits::default(),
            "downlevel" => wgpu_types::Limits::downlevel_defaults(),
            "webgl2" => wgpu_types::Limits::downlevel_webgl2_defaults(),
            _ => return None,
        };
        Some(Limits::from(&set))
    }

    /// Limits from a limits file: its `base` set (`default` when absent) with the fields it
    /// names replaced. Errors are positioned in the file.
    pub fn load(path: &Path) -> Result<Limits, Errors> {
        let (file, map) = load_ron::<LimitsFile>(path)?;
        let base = file.base.as_deref().unwrap_or("default");
        let Some(mut l) = Limits::named(base) else {
            let (line, column) = map.locate_nearest(&[PathSeg::field("base")]);
            return Err(GraphError::new(
                path,
                (line, column),
                format!(
                    "unknown limit set `{base}` (expected one of: {})",
                    LIMIT_SETS.join(", ")
                ),
            )
            .into());
        };
        let set = |field: &mut u32, v: Option<u32>| *field = v.unwrap_or(*field);
        set(
            &mut l.max_texture_dimension_2d,
            file.max_texture_dimension_2d,
        );
        set(
            &mut l.max_texture_dimension_3d,
            file.max_texture_dimension_3d,
        );
        set(
            &mut l.max_texture_array_layers,
            file.max_texture_array_layers,
        );
        set(
            &mut l.max_compute_workgroups_per_dimension,
            file.max_compute_workgroups_per_dimension,
        );
        l.max_compute_workgroup_size = file
            .max_compute_workgroup_size
            .unwrap_or(l.max_compute_workgroup_size);
        let set64 = |field: &mut u64, v: Option<u64>| *field = v.unwrap_or(*field);
        set64(
            &mut l.max_storage_buffer_binding_size,
            file.max_storage_buffer_binding_size,
        );
        set64(
            &mut l.max_uniform_buffer_binding_size,
            file.max_uniform_buffer_binding_size,
        );
        set64(&mut l.max_buffer_size, file.max_buffer_size);
        l.budget_bytes = file.budget_bytes;
        Ok(l)
    }

    /// What fits both: the smaller of each limit, and the smaller budget.
    pub fn min(self, other: &Limits) -> Limits {
        let size =
            |i: usize| self.max_compute_workgroup_size[i].min(other.max_compute_workgroup_size[i]);
        Limits {
            max_texture_dimension_2d: self
                .max_texture_dimension_2d
                .min(other.max_texture_dimension_2d),
            max_texture_dimension_3d: self
                .max_texture_dimension_3d
                .min(other.max_texture_dimension_3d),
            max_texture_array_layers: self
                .max_texture_array_layers
                .min(other.max_texture_array_layers),
            max_compute_workgroups_per_dimension: self
                .max_compute_workgroups_per_dimension
                .min(other.max_compute_workgroups_per_dimension),
            max_compute_workgroup_size: [size(0), size(1), size(2)],
            max_storage_buffer_binding_size: self
                .max_storage_buffer_binding_size
                .min(other.max_storage_buffer_binding_size),
            max_uniform_buffer_binding_size: self
                .max_uniform_buffer_binding_size
                .min(other.max_uniform_buffer_binding_size),
            max_buffer_size: self.max_buffer_size.min(other.max_buffer_size),
            budget_bytes: match (self.budget_bytes, other.budget_bytes) {
                (Some(a), Some(b)) => Some(a.min(b)),
                (a, b) => a.or(b),
            },
        }
    }
}
