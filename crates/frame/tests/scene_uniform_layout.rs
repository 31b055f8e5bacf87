//! The Rust uniform structs and `shaders/common/scene_types.wgsl` (and
//! `shaders/common/cascades_types.wgsl`) agree byte for byte: naga's member offsets and struct
//! sizes against `offset_of!` and `size_of`.

use epigraph_scene::cascades::CascadesUniform;
use epigraph_scene::uniforms::{
    CameraUniform, LightUniform, MediumUniform, PrimitiveGpu, SurfacesUniform,
};
use std::mem::{offset_of, size_of};
use std::path::PathBuf;

fn wgsl_layout(file: &str, name: &str) -> (u32, Vec<(String, u32)>) {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shaders");
    let shader = epigraph_resources::shader::load_shader(&root, file.as_ref())
        .unwrap_or_else(|e| panic!("{e}"));
    let ty = shader
        .module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("no WGSL struct {name}"))
        .1;
    match &ty.inner {
        naga::TypeInner::Struct { members, span } => (
            *span,
            members
                .iter()
                .map(|m| (m.name.clone().unwrap_or_default(), m.offset))
                .collect(),
        ),
        other => panic!("{name} is {other:?}"),
    }
}

macro_rules! assert_layout {
    ($wgsl:literal, $ty:ty, [$($field:ident),* $(,)?]) => {
        assert_layout!("common/scene_types.wgsl", $wgsl, $ty, [$($field),*])
    };
    ($file:literal, $wgsl:literal, $ty:ty, [$($field:ident),* $(,)?]) => {{
        let (span, members) = wgsl_layout($file, $wgsl);
        assert_eq!(span as usize, size_of::<$ty>(), "size of {}", $wgsl);
        let rust: Vec<(String, u32)> = vec![$((stringify!($field).to_owned(), offset_of!($ty, $field) as u32)),*];
        assert_eq!(members, rust, "member offsets of {}", $wgsl);
    }};
}

#[test]
fn camera_matches() {
    assert_layout!(
        "Camera",
        CameraUniform,
        [
            view,
            proj,
            view_proj,
            inv_view_proj,
            position,
            forward,
            clip,
            screen
        ]
    );
    assert_eq!(size_of::<CameraUniform>(), 320);
}

#[test]
fn light_matches() {
    assert_layout!(
        "Light",
        LightUniform,
        [
            view_proj,
            view,
            inv_view_proj,
            position,
            direction,
            radiance,
            params,
            kind,
            frustum
        ]
    );
    assert_eq!(size_of::<LightUniform>(), 288);
}

#[test]
fn medium_matches() {
    assert_layout!("Medium", MediumUniform, [rayleigh, mie, extinction, phase]);
    assert_eq!(size_of::<MediumUniform>(), 64);
}

#[test]
fn primitive_matches() {
    assert_layout!("Primitive", PrimitiveGpu, [kind, a, b, albedo]);
    assert_eq!(size_of::<PrimitiveGpu>(), 64);
}

#[test]
fn surfaces_matches() {
    assert_layout!(
        "Surfaces",
        SurfacesUniform,
        [
            counts,
            ambient,
            glass_center,
            glass_normal,
            glass_u,
            glass_v,
            glass_colors
        ]
    );
    assert_eq!(size_of::<SurfacesUniform>(), 224);
}

#[test]
fn cascades_matches() {
    assert_layout!(
        "common/cascades_types.wgsl",
        "Cascades",
        CascadesUniform,
        [world_to_shadow, ranges, counts]
    );
    // 8 matrices, 8 ranges and the counts: the WGSL arrays hold MAX_CASCADES too.
    assert_eq!(size_of::<CascadesUniform>(), 8 * 64 + 8 * 16 + 16);
}
