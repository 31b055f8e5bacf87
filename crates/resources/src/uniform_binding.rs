//! How the executor binds a graph's uniform blocks, chosen per adapter: lavapipe specialises
//! pipelines on uniform values (see [`UniformBinding::for_adapter`]), every other driver gets
//! plain uniform buffers.

use std::fmt;
use wgpu::AdapterInfo;

/// Environment variable that overrides the binding mode for every executor of the process
/// (`uniform`, `storage` or `storage-copied`), e.g. to time the modes against each other.
pub const UNIFORM_BINDING_VAR: &str = "EPIGRAPH_UNIFORM_BINDING";

/// How uniform blocks reach the shaders.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum UniformBinding {
    /// Uniform buffers, as the WGSL declares them.
    Uniform,
    /// Read-only storage buffers, read where the WGSL reads them.
    Storage,
    /// Compute passes: read-only storage buffers, each copied once into a private variable
    /// at the entry point, which every later read uses. Vertex and fragment stages: uniform
    /// buffers read through an index lavapipe cannot prove zero (`opaque_uniforms`), else
    /// storage read in place.
    StorageCopied,
}

impl UniformBinding {
    /// Every mode, in the order the docs list them.
    pub const ALL: [UniformBinding; 3] = [
        UniformBinding::Uniform,
        UniformBinding::Storage,
        UniformBinding::StorageCopied,
    ];

    /// The mode's name, as [`UNIFORM_BINDING_VAR`] and the reports spell it.
    pub fn name(self) -> &'static str {
        match self {
            UniformBinding::Uniform => "uniform",
            UniformBinding::Storage => "storage",
            UniformBinding::StorageCopied => "storage-copied",
        }
    }

    /// The mode named `name`, or an error listing the names.
    pub fn parse(name: &str) -> Result<UniformBinding, String> {
        UniformBinding::ALL
            .into_iter()
            .find(|m| m.name() == name.trim())
            .ok_or_else(|| {
                let names: Vec<_> = UniformBinding::ALL.iter().map(|m| m.name()).collect();
                format!(
                    "{UNIFORM_BINDING_VAR}={name:?}: not a binding mode (one of {})",
                    names.join(", ")
                )
            })
    }

    /// The default for an adapter: lavapipe (Mesa's Vulkan on llvmpipe) inlines the uniform
    /// values that steer branches and compiles the pipeline again, on every bind in Mesa 22
    /// (and per distinct value set later), keeping each copy; it gets storage buffers copied
    /// at the entry point (and render passes uniform buffers through the opaque index).
    /// Every other adapter gets uniform buffers.
    pub fn default_for(info: &AdapterInfo) -> UniformBinding {
        if specialises_on_uniforms(info) {
            UniformBinding::StorageCopied
        } else {
            UniformBinding::Uniform
        }
    }

    /// [`UNIFORM_BINDING_VAR`] when it is set, else [`UniformBinding::default_for`].
    pub fn for_adapter(info: &AdapterInfo) -> Result<UniformBinding, String> {
        match std::env::var(UNIFORM_BINDING_VAR) {
            Ok(name) if !name.trim().is_empty() => UniformBinding::parse(&name),
            _ => Ok(UniformBinding::default_for(info)),
        }
    }

    /// Whether blocks are bound as storage buffers (so their buffers need STORAGE usage).
    pub fn as_storage(self) -> bool {
        self != UniformBinding::Uniform
    }
}

impl fmt::Display for UniformBinding {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Whether the adapter's driver specialises shaders on uniform values: lavapipe, the Vulkan
/// driver on llvmpipe.
pub fn specialises_on_uniforms(info: &AdapterInfo) -> bool {
    info.backend == wgpu::Backend::Vulkan
        && (info.driver.to_ascii_lowercase().contains("llvmpipe")
            || info.name.to_ascii_lowercase().contains("llvmpipe"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gpu::tests::info;
    use wgpu::DeviceType;

    #[test]
    fn only_vulkan_llvmpipe_specialises_on_uniforms() {
        let lvp = info("llvmpipe (LLVM 15)", wgpu::Backend::Vulkan, DeviceType::Cpu);
        assert!(specialises_on_uniforms(&lvp));
        assert_eq!(
            UniformBinding::default_for(&lvp),
            UniformBinding::StorageCopied
        );
        let gl = info("llvmpipe (LLVM 15)", wgpu::Backend::Gl, DeviceType::Cpu);
        assert!(!specialises_on_uniforms(&gl));
        let gpu = info(
            "NVIDIA H100",
            wgpu::Backend::Vulkan,
            DeviceType::DiscreteGpu,
        );
        assert_eq!(UniformBinding::default_for(&gpu), UniformBinding::Uniform);
    }

    #[test]
    fn names_round_trip_and_unknown_names_list_the_modes() {
        for mode in UniformBinding::ALL {
            assert_eq!(UniformBinding::parse(mode.name()), Ok(mode));
        }
        let err = UniformBinding::parse("ubo").unwrap_err();
        assert!(
            err.contains("\"ubo\"") && err.contains("storage-copied"),
            "{err}"
        );
    }
}
