//! Texture formats and features by name, and the exact byte size of a texture.

use crate::plan::{Features, TextureDimension, TextureFormat};
use wgpu_types::TextureAspect;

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

/// Bytes of one texel block of a single-plane format, every aspect together; `None` for a
/// multi-planar format, whose planes [`texture_bytes`] counts one by one.
///
/// wgpu does not say what a driver allocates, and the compiler's budgets must be exactly what
/// the executor's pool counts, so both count through this one function. Where the figure is
/// a choice it is: depth24plus 4 (24 bits padded to a word), depth24plus-stencil8 4 (the
/// packed D24S8 word the slides' budgets assume), depth32float-stencil8 8 (32-bit depth,
/// 8-bit stencil and 24 bits of padding: D3D12's D32_FLOAT_S8X24_UINT and wgpu-types'
/// footprint figure), rounding a budget up where drivers differ, never down to the 5 bytes
/// the two aspects copy as.
fn block_bytes(format: TextureFormat) -> Option<u32> {
    match format {
        TextureFormat::Depth24Plus | TextureFormat::Depth24PlusStencil8 => Some(4),
        TextureFormat::Depth32FloatStencil8 => Some(8),
        other => other.block_copy_size(None),
    }
}

/// Exact bytes of a texture: block size x blocks x depth or layers, summed over mips, each mip
/// level halving the extent and rounding down to at least 1 (3D textures halve depth too). A
/// multi-planar format (nv12, p010) sums its planes, each in its own format and subsampled
/// extent.
pub fn texture_bytes(
    format: TextureFormat,
    dimension: TextureDimension,
    size: [u32; 3],
    mips: u32,
) -> u64 {
    if let Some(block) = block_bytes(format) {
        return single_plane_bytes(format, u64::from(block), dimension, size, mips);
    }
    (0..format.planes().unwrap_or(0))
        .filter_map(|plane| {
            let aspect = TextureAspect::from_plane(plane)?;
            let plane_format = format.aspect_specific_format(aspect)?;
            let (sx, sy) = format.subsampling_factors(Some(plane));
            let extent = [size[0].div_ceil(sx), size[1].div_ceil(sy), size[2]];
            Some(texture_bytes(plane_format, dimension, extent, mips))
        })
        .fold(0u64, u64::saturating_add)
}

fn single_plane_bytes(
    format: TextureFormat,
    block: u64,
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
            blocks.saturating_mul(u64::from(d)).saturating_mul(block)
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
        assert_eq!(
            parse_feature("float32_blendable"),
            Some(Features::FLOAT32_BLENDABLE)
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
    }
}
