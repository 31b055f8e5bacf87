//! Bytes per texel block of every texture format the graph schema accepts, stated here from
//! the WebGPU texel block tables (and the documented depth choices), against the one count
//! that both the compiler's budgets and the executor's pool use.

use epigraph_graph::formats::{format_name, parse_format, texture_bytes};
use epigraph_graph::plan::{TextureDimension, TextureFormat};

/// Every single-plane, non-ASTC format name the parser accepts, with its bytes per 1x1 or
/// 4x4 block.
const FORMATS: &[(&str, u64)] = &[
    ("r8unorm", 1),
    ("r8snorm", 1),
    ("r8uint", 1),
    ("r8sint", 1),
    ("r16uint", 2),
    ("r16sint", 2),
    ("r16unorm", 2),
    ("r16snorm", 2),
    ("r16float", 2),
    ("rg8unorm", 2),
    ("rg8snorm", 2),
    ("rg8uint", 2),
    ("rg8sint", 2),
    ("r32uint", 4),
    ("r32sint", 4),
    ("r32float", 4),
    ("rg16uint", 4),
    ("rg16sint", 4),
    ("rg16unorm", 4),
    ("rg16snorm", 4),
    ("rg16float", 4),
    ("rgba8unorm", 4),
    ("rgba8unorm-srgb", 4),
    ("rgba8snorm", 4),
    ("rgba8uint", 4),
    ("rgba8sint", 4),
    ("bgra8unorm", 4),
    ("bgra8unorm-srgb", 4),
    ("rgb10a2uint", 4),
    ("rgb10a2unorm", 4),
    ("rg11b10ufloat", 4),
    ("rgb9e5ufloat", 4),
    ("r64uint", 8),
    ("rg32uint", 8),
    ("rg32sint", 8),
    ("rg32float", 8),
    ("rgba16uint", 8),
    ("rgba16sint", 8),
    ("rgba16unorm", 8),
    ("rgba16snorm", 8),
    ("rgba16float", 8),
    ("rgba32uint", 16),
    ("rgba32sint", 16),
    ("rgba32float", 16),
    ("stencil8", 1),
    ("depth16unorm", 2),
    // A choice: 24 bits of depth padded to a word.
    ("depth24plus", 4),
    // A choice: the packed D24S8 word.
    ("depth24plus-stencil8", 4),
    ("depth32float", 4),
    // A choice: 4 depth + 1 stencil + 3 padding, not the 5 bytes the aspects copy as.
    ("depth32float-stencil8", 8),
    ("bc1-rgba-unorm", 8),
    ("bc1-rgba-unorm-srgb", 8),
    ("bc2-rgba-unorm", 16),
    ("bc2-rgba-unorm-srgb", 16),
    ("bc3-rgba-unorm", 16),
    ("bc3-rgba-unorm-srgb", 16),
    ("bc4-r-unorm", 8),
    ("bc4-r-snorm", 8),
    ("bc5-rg-unorm", 16),
    ("bc5-rg-snorm", 16),
    ("bc6h-rgb-ufloat", 16),
    ("bc6h-rgb-float", 16),
    ("bc7-rgba-unorm", 16),
    ("bc7-rgba-unorm-srgb", 16),
    ("etc2-rgb8unorm", 8),
    ("etc2-rgb8unorm-srgb", 8),
    ("etc2-rgb8a1unorm", 8),
    ("etc2-rgb8a1unorm-srgb", 8),
    ("etc2-rgba8unorm", 16),
    ("etc2-rgba8unorm-srgb", 16),
    ("eac-r11unorm", 8),
    ("eac-r11snorm", 8),
    ("eac-rg11unorm", 16),
    ("eac-rg11snorm", 16),
];

/// The ASTC block extents the parser accepts; every ASTC block is 16 bytes.
const ASTC_BLOCKS: &[(u32, u32)] = &[
    (4, 4),
    (5, 4),
    (5, 5),
    (6, 5),
    (6, 6),
    (8, 5),
    (8, 6),
    (8, 8),
    (10, 5),
    (10, 6),
    (10, 8),
    (10, 10),
    (12, 10),
    (12, 12),
];

fn parsed(name: &str) -> TextureFormat {
    let format = parse_format(name).unwrap_or_else(|| panic!("`{name}` does not parse"));
    assert_eq!(format_name(format), name, "spelling of {format:?}");
    format
}

fn bytes_2d(format: TextureFormat, width: u32, height: u32) -> u64 {
    texture_bytes(format, TextureDimension::D2, [width, height, 1], 1)
}

/// Compressed names carry their block in wgpu's spelling: bc, etc2 and eac are 4x4.
fn block_extent(name: &str) -> (u32, u32) {
    let compressed = ["bc", "etc2-", "eac-"].iter().any(|p| name.starts_with(p));
    if compressed {
        (4, 4)
    } else {
        (1, 1)
    }
}

#[test]
fn every_plain_format_counts_its_block_bytes() {
    assert_eq!(FORMATS.len(), 74);
    for &(name, bytes) in FORMATS {
        let format = parsed(name);
        let (bw, bh) = block_extent(name);
        assert_eq!(bytes_2d(format, bw, bh), bytes, "{name}: one block");
        // One texel past a block edge costs a whole block more in each direction.
        assert_eq!(bytes_2d(format, bw + 1, bh + 1), 4 * bytes, "{name}");
    }
}

#[test]
fn every_astc_format_counts_16_bytes_a_block() {
    let mut count = 0;
    for &(bw, bh) in ASTC_BLOCKS {
        for channel in ["unorm", "unorm-srgb", "hdr"] {
            let name = format!("astc-{bw}x{bh}-{channel}");
            let format = parsed(&name);
            assert_eq!(bytes_2d(format, bw, bh), 16, "{name}");
            assert_eq!(bytes_2d(format, 2 * bw, bh + 1), 64, "{name}");
            count += 1;
        }
    }
    assert_eq!(count, 42);
}

#[test]
fn multi_planar_formats_sum_a_full_luma_and_a_quarter_chroma_plane() {
    // nv12: 1 byte of luma per texel, 2 bytes of chroma per 2x2 texels.
    let nv12 = parsed("nv12");
    assert_eq!(bytes_2d(nv12, 2, 2), 4 + 2);
    assert_eq!(bytes_2d(nv12, 1280, 720), 1280 * 720 * 3 / 2);
    // p010: 2 bytes of luma per texel, 4 bytes of chroma per 2x2 texels.
    let p010 = parsed("p010");
    assert_eq!(bytes_2d(p010, 2, 2), 8 + 4);
    assert_eq!(bytes_2d(p010, 1280, 720), 1280 * 720 * 3);
}

#[test]
fn names_outside_the_schema_are_refused() {
    for name in [
        "depth24unorm-stencil8",
        "astc-3x3-unorm",
        "astc-4x4",
        "RGBA8Unorm",
    ] {
        assert_eq!(parse_format(name), None, "{name}");
    }
}
