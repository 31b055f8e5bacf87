//! Texture formats and features by name, and the exact byte size of a texture.

use crate::plan::{Features, TextureDimension, TextureFormat};

/// The format wgpu-types spells `name` (`"rgba16float"`, `"depth32float"`).
pub fn parse_format(name: &str) -> Option<TextureFormat> {
    serde_json::from_value(serde_json::Value::String(name.to_owned())).ok()
}

/// The wgpu-types spelling of a format.
pub fn format_name(format: TextureFormat) -> String {
    match serde_json::to_value(format) {
        Ok(serde_json::Value::String(s)) => s,
        _ => format!("{format:?}"),
    }
}

/// The feature a snake-case name (`"float32_filterable"`) stands for.
pub fn parse_feature(name: &str) -> Option<Features> {
    if name.chars().any(|c| c.is_ascii_uppercase()) {
        return None;
    }
    Features::from_name(&name.to_ascii_uppercase())
}

/// Bytes per texel block. Depth formats use the figures documented in the README: wgpu does
/// not say what a driver allocates, so depth24plus counts 4 and depth32float-stencil8 8.
pub fn block_bytes(format: TextureFormat) -> u64 {
    let bytes = match format {
        TextureFormat::Stencil8 => 1,
        TextureFormat::Depth16Unorm => 2,
        TextureFormat::Depth24Plus
        | TextureFormat::Depth24PlusStencil8
        | TextureFormat::Depth32Float => 4,
        TextureFormat::Depth32FloatStencil8 => 8,
        TextureFormat::NV12 | TextureFormat::P010 => 0,
        other => other.block_copy_size(None).unwrap_or(0),
    };
    u64::from(bytes)
}

/// Exact bytes of a texture: block size x blocks x depth or layers, summed over mips, each mip
/// level halving the extent and rounding down to at least 1 (3D textures halve depth too).
pub fn texture_bytes(
    format: TextureFormat,
    dimension: TextureDimension,
    size: [u32; 3],
    mips: u32,
) -> u64 {
    let (bw, bh) = format.block_dimensions();
    (0..mips)
        .map(|level| {
            let w = (size[0] >> level).max(1);
            let h = (size[1] >> level).max(1);
            let d = match dimension {
                TextureDimension::D3 => (size[2] >> level).max(1),
                _ => size[2],
            };
            let blocks = u64::from(w.div_ceil(bw)) * u64::from(h.div_ceil(bh));
            // Saturates rather than overflowing on absurd extents (reported elsewhere).
            blocks
                .saturating_mul(u64::from(d))
                .saturating_mul(block_bytes(format))
        })
        .fold(0u64, u64::saturating_add)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn format_names_round_trip_as_wgpu_spells_them() {
        assert_eq!(
            parse_format("rgba16float"),
            Some(TextureFormat::Rgba16Float)
        );
        assert_eq!(
            parse_format("depth32float"),
            Some(TextureFormat::Depth32Float)
        );
        assert_eq!(parse_format("r32uint"), Some(TextureFormat::R32Uint));
        assert_eq!(parse_format("RGBA16Float"), None);
        assert_eq!(format_name(TextureFormat::Rg32Float), "rg32float");
    }

    #[test]
    fn feature_names_are_snake_case() {
        assert_eq!(
            parse_feature("float32_filterable"),
            Some(Features::FLOAT32_FILTERABLE)
        );
        assert_eq!(parse_feature("FLOAT32_FILTERABLE"), None);
        assert_eq!(parse_feature("float32_filterble"), None);
    }

    #[test]
    fn bytes_sum_mips_with_halved_extents() {
        let f = TextureFormat::Rgba16Float;
        assert_eq!(
            texture_bytes(f, TextureDimension::D2, [256, 144, 1], 1),
            256 * 144 * 8
        );
        // 8x2, 4x1, 2x1, 1x1 at 4 bytes each.
        let r = TextureFormat::R32Float;
        assert_eq!(
            texture_bytes(r, TextureDimension::D2, [8, 2, 1], 4),
            (16 + 4 + 2 + 1) * 4
        );
        // A 3D texture halves depth; a 2D array keeps its layers.
        assert_eq!(
            texture_bytes(r, TextureDimension::D3, [4, 4, 4], 2),
            (64 + 8) * 4
        );
        assert_eq!(
            texture_bytes(r, TextureDimension::D2, [4, 4, 3], 2),
            (16 + 4) * 3 * 4
        );
        let bc1 = TextureFormat::Bc1RgbaUnorm;
        assert_eq!(
            texture_bytes(bc1, TextureDimension::D2, [6, 6, 1], 1),
            4 * 8
        );
        assert_eq!(block_bytes(TextureFormat::Depth24PlusStencil8), 4);
        assert_eq!(block_bytes(TextureFormat::Depth32FloatStencil8), 8);
    }
}
