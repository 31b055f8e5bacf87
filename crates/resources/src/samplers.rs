//! The fixed sampler set, bound by WGSL global name.

use wgpu::{AddressMode, FilterMode, SamplerBindingType};

/// The name, binding type and purpose of each built-in sampler.
pub const SAMPLERS: [(&str, SamplerBindingType); 3] = [
    ("linear_clamp", SamplerBindingType::Filtering),
    ("point_clamp", SamplerBindingType::NonFiltering),
    ("shadow_compare", SamplerBindingType::Comparison),
];

/// The binding type of a built-in sampler name, `None` if the name is not one.
pub fn sampler_type(name: &str) -> Option<SamplerBindingType> {
    SAMPLERS.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

/// The created samplers.
#[derive(Debug, Clone)]
pub struct Samplers {
    linear_clamp: wgpu::Sampler,
    point_clamp: wgpu::Sampler,
    shadow_compare: wgpu::Sampler,
    /// Whether `shadow_compare` clamps to an opaque-white border (else to the edge).
    pub shadow_border: bool,
}

impl Samplers {
    /// Creates the set; `shadow_compare` uses a white border where the device has
    /// ADDRESS_MODE_CLAMP_TO_BORDER, so lookups outside the map count as lit.
    pub fn new(device: &wgpu::Device) -> Self {
        let clamp = |label, filter| {
            device.create_sampler(&wgpu::SamplerDescriptor {
                label: Some(label),
                address_mode_u: AddressMode::ClampToEdge,
                address_mode_v: AddressMode::ClampToEdge,
                address_mode_w: AddressMode::ClampToEdge,
                mag_filter: filter,
                min_filter: filter,
                mipmap_filter: match filter {
                    FilterMode::Linear => wgpu::MipmapFilterMode::Linear,
                    FilterMode::Nearest => wgpu::MipmapFilterMode::Nearest,
                },
                ..Default::default()
            })
        };
        let shadow_border = device
            .features()
            .contains(wgpu::Features::ADDRESS_MODE_CLAMP_TO_BORDER);
        let shadow_mode = if shadow_border {
            AddressMode::ClampToBorder
        } else {
            AddressMode::ClampToEdge
        };
        let shadow_compare = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("shadow_compare"),
            address_mode_u: shadow_mode,
            address_mode_v: shadow_mode,
            address_mode_w: shadow_mode,
            mag_filter: FilterMode::Linear,
            min_filter: FilterMode::Linear,
            compare: Some(wgpu::CompareFunction::LessEqual),
            border_color: shadow_border.then_some(wgpu::SamplerBorderColor::OpaqueWhite),
            ..Default::default()
        });
        Samplers {
            linear_clamp: clamp("linear_clamp", FilterMode::Linear),
            point_clamp: clamp("point_clamp", FilterMode::Nearest),
            shadow_compare,
            shadow_border,
        }
    }

    /// The sampler bound to a WGSL global of this name.
    pub fn get(&self, name: &str) -> Option<&wgpu::Sampler> {
        match name {
            "linear_clamp" => Some(&self.linear_clamp),
            "point_clamp" => Some(&self.point_clamp),
            "shadow_compare" => Some(&self.shadow_compare),
            _ => None,
        }
    }
}
