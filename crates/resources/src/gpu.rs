//! Headless device selection: a hardware adapter first, lavapipe as the fallback, an
//! environment variable to pick one by name or backend.

use std::fmt;
#[cfg(not(target_arch = "wasm32"))]
use wgpu::Backends;
use wgpu::{Adapter, AdapterInfo, DeviceType, Features, Limits};

/// Environment variable that picks an adapter by name substring, backend or device type.
pub const ADAPTER_ENV: &str = "EPIGRAPH_ADAPTER";

/// What the caller needs from a device.
#[derive(Debug, Clone, Default)]
pub struct GpuRequest {
    /// Features the device must have (usually `Plan::features`).
    pub features: Features,
    /// Adapter filter; `None` reads [`ADAPTER_ENV`]. Matches a substring of the adapter name,
    /// a backend (`vulkan`, `gl`, `metal`, `dx12`) or a device type (`cpu`, `discrete`, ...),
    /// case-insensitively.
    pub adapter: Option<String>,
    /// Skip TIMESTAMP_QUERY even where the adapter has it.
    pub no_timestamps: bool,
}

/// Why no device could be created.
#[derive(Debug, thiserror::Error)]
pub enum GpuError {
    /// No adapter at all.
    #[error(
        "no wgpu adapter found; on Linux without a GPU install the software Vulkan driver: \
         `apt-get install mesa-vulkan-drivers libvulkan1`"
    )]
    NoAdapter,
    /// The filter matched nothing.
    #[error("no adapter matches {ADAPTER_ENV}={filter:?}; available: {available}")]
    NoMatch {
        /// The filter as given.
        filter: String,
        /// The adapters that exist, one description each.
        available: String,
    },
    /// The chosen adapter is GL (no Vulkan adapter was found or chosen) and lacks features
    /// the plan needs; GL in wgpu does not offer them.
    #[error(
        "adapter {adapter:?} (GL) lacks features the graph needs: {missing}; a Vulkan adapter \
         has them: on Linux without a GPU install the software Vulkan driver: \
         `apt-get install mesa-vulkan-drivers libvulkan1`"
    )]
    GlMissingFeatures {
        /// Adapter name.
        adapter: String,
        /// Missing feature names.
        missing: String,
    },
    /// The chosen adapter lacks features the plan needs.
    #[error("adapter {adapter:?} lacks features the graph needs: {missing}")]
    MissingFeatures {
        /// Adapter name.
        adapter: String,
        /// Missing feature names.
        missing: String,
    },
    /// Device creation failed.
    #[error("adapter {adapter:?} refused to create a device: {source}")]
    Device {
        /// Adapter name.
        adapter: String,
        /// The wgpu error.
        source: wgpu::RequestDeviceError,
    },
}

/// An open device with what was learned about its adapter.
#[derive(Debug, Clone)]
pub struct Gpu {
    /// The adapter.
    pub adapter: Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// Name, backend, device type, driver.
    pub info: AdapterInfo,
    /// Features enabled on the device.
    pub features: Features,
    /// Limits of the device (the adapter's own).
    pub limits: Limits,
}

impl Gpu {
    /// Opens a device on the preferred adapter with the requested features.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn new(request: &GpuRequest) -> Result<Gpu, GpuError> {
        let filter = request
            .adapter
            .clone()
            .or_else(|| std::env::var(ADAPTER_ENV).ok())
            .filter(|f| !f.trim().is_empty());
        // GL is probed only when nothing else matches: its EGL probing is slow and noisy on
        // headless machines.
        let primary = enumerate(Backends::PRIMARY);
        let adapter = match choose(primary, filter.as_deref()) {
            Ok(adapter) => adapter,
            Err(_) => {
                let all = enumerate(Backends::all());
                if all.is_empty() {
                    return Err(GpuError::NoAdapter);
                }
                choose(all, filter.as_deref())?
            }
        };
        Gpu::with_adapter(adapter, request)
    }

    /// Opens a device on `adapter` with the requested features (`request.adapter` is not
    /// read): for a host that chose the adapter itself, e.g. one compatible with its window's
    /// surface.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn with_adapter(adapter: Adapter, request: &GpuRequest) -> Result<Gpu, GpuError> {
        pollster::block_on(Gpu::open_adapter(adapter, request))
    }

    /// [`Self::with_adapter`] without waiting: the device request is awaited, which is how
    /// a web page gets its device (on the adapter the browser gave for its canvas).
    pub async fn open_adapter(adapter: Adapter, request: &GpuRequest) -> Result<Gpu, GpuError> {
        let info = adapter.get_info();
        let missing = request.features - adapter.features();
        if !missing.is_empty() {
            let (adapter, missing) = (info.name.clone(), feature_names(missing));
            return Err(match info.backend {
                wgpu::Backend::Gl => GpuError::GlMissingFeatures { adapter, missing },
                _ => GpuError::MissingFeatures { adapter, missing },
            });
        }
        // Besides the plan's features, the executor's own optional ones: GPU timing and the
        // white border of `shadow_compare`.
        let mut features =
            request.features | (adapter.features() & Features::ADDRESS_MODE_CLAMP_TO_BORDER);
        if !request.no_timestamps {
            features |= adapter.features() & Features::TIMESTAMP_QUERY;
        }
        let limits = adapter.limits();
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("epigraph"),
                required_features: features,
                required_limits: limits.clone(),
                ..Default::default()
            })
            .await
            .map_err(|source| GpuError::Device {
                adapter: info.name.clone(),
                source,
            })?;
        Ok(Gpu {
            adapter,
            device,
            queue,
            info,
            features,
            limits,
        })
    }

    /// Whether per-pass GPU timing is available.
    pub fn has_timestamps(&self) -> bool {
        self.features.contains(Features::TIMESTAMP_QUERY)
    }
}

impl fmt::Display for Gpu {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", describe(&self.info))
    }
}

/// Environment variable that turns Mesa's device-select Vulkan layer off.
#[cfg(not(target_arch = "wasm32"))]
const NO_DEVICE_SELECT: &str = "NODEVICE_SELECT";

/// Turns Mesa's device-select layer off unless the user set it: it orders adapters, which
/// [`choose`] does itself, and on a headless machine its Wayland probe prints
/// `XDG_RUNTIME_DIR is invalid` on every run.
#[cfg(not(target_arch = "wasm32"))]
fn quiet_device_select() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        if std::env::var_os(NO_DEVICE_SELECT).is_none() {
            std::env::set_var(NO_DEVICE_SELECT, "1");
        }
    });
}

#[cfg(not(target_arch = "wasm32"))]
fn enumerate(backends: Backends) -> Vec<Adapter> {
    quiet_device_select();
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends,
        ..wgpu::InstanceDescriptor::new_without_display_handle()
    });
    pollster::block_on(instance.enumerate_adapters(backends))
}

/// One line about an adapter: name, backend, device type.
pub fn describe(info: &AdapterInfo) -> String {
    format!("{} ({:?}, {:?})", info.name, info.backend, info.device_type)
}

/// Space-separated names of a feature set, as wgpu spells them.
pub(crate) fn feature_names(features: Features) -> String {
    features
        .iter_names()
        .map(|(name, _)| name.to_ascii_lowercase())
        .collect::<Vec<_>>()
        .join(", ")
}

/// The preferred adapter among `adapters` that matches `filter` (see [`GpuRequest::adapter`]):
/// hardware first, Vulkan before GL.
pub fn choose(adapters: Vec<Adapter>, filter: Option<&str>) -> Result<Adapter, GpuError> {
    let available = adapters
        .iter()
        .map(|a| describe(&a.get_info()))
        .collect::<Vec<_>>()
        .join("; ");
    let mut candidates: Vec<Adapter> = match filter {
        Some(f) => adapters
            .into_iter()
            .filter(|a| matches_filter(&a.get_info(), f))
            .collect(),
        None => adapters,
    };
    // Hardware first; among equals, Vulkan before GL (lavapipe and llvmpipe both appear).
    candidates.sort_by_key(|a| {
        let info = a.get_info();
        (
            rank(info.device_type),
            info.backend != wgpu::Backend::Vulkan,
        )
    });
    candidates
        .into_iter()
        .next()
        .ok_or_else(|| GpuError::NoMatch {
            filter: filter.unwrap_or_default().to_owned(),
            available,
        })
}

fn rank(device_type: DeviceType) -> u8 {
    match device_type {
        DeviceType::DiscreteGpu => 0,
        DeviceType::IntegratedGpu => 1,
        DeviceType::VirtualGpu => 2,
        DeviceType::Other => 3,
        DeviceType::Cpu => 4,
    }
}

/// Whether an adapter matches a user filter (name substring, backend or device type).
fn matches_filter(info: &AdapterInfo, filter: &str) -> bool {
    let f = filter.trim().to_ascii_lowercase();
    let backend = format!("{:?}", info.backend).to_ascii_lowercase();
    let kind = format!("{:?}", info.device_type).to_ascii_lowercase();
    info.name.to_ascii_lowercase().contains(&f) || backend == f || kind.contains(&f)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    pub(crate) fn info(name: &str, backend: wgpu::Backend, device_type: DeviceType) -> AdapterInfo {
        AdapterInfo {
            name: name.to_owned(),
            ..AdapterInfo::new(device_type, backend)
        }
    }

    #[test]
    fn filter_matches_name_backend_and_type() {
        let lvp = info("llvmpipe (LLVM 19)", wgpu::Backend::Vulkan, DeviceType::Cpu);
        assert!(matches_filter(&lvp, "LLVMpipe"));
        assert!(matches_filter(&lvp, "vulkan"));
        assert!(matches_filter(&lvp, "cpu"));
        assert!(!matches_filter(&lvp, "gl"));
        assert!(!matches_filter(&lvp, "nvidia"));
        let gpu = info(
            "NVIDIA H100",
            wgpu::Backend::Vulkan,
            DeviceType::DiscreteGpu,
        );
        assert!(matches_filter(&gpu, "discrete"));
        assert!(rank(gpu.device_type) < rank(lvp.device_type));
    }

    #[test]
    fn feature_names_are_lower_case_wgpu_names() {
        let names = feature_names(Features::TIMESTAMP_QUERY | Features::FLOAT32_FILTERABLE);
        assert!(names.contains("timestamp_query"), "{names}");
        assert!(names.contains("float32_filterable"), "{names}");
    }
}
