//! Blending draws: a `Render` pass's `blend` reaches the plan as a `Draw` pass's does, and a
//! blend into a colour target its format cannot blend under the declared features is an
//! error at the attachment.

mod common;

use common::pos;
use epigraph_graph::plan::{PassKind, Plan};
use epigraph_graph::{compile, load_str, Errors, ParamSet};
use std::path::Path;
use wgpu_types::{BlendComponent, BlendFactor, BlendOperation, BlendState};

/// One draw of `kind` into a target of `format`, under `features`.
fn graph(kind: &str, format: &str, features: &str) -> String {
    format!(
        r#"(
    version: 1,
    features: [{features}],
    geometry: [(name: "meshes", attributes: [(name: "position", format: "float32x3")])],
    textures: [(name: "target", format: "{format}", width: 8, height: 8)],
    exports: ["target"],
    passes: [
        (name: "draw", kind: {kind}, shader: "d.wgsl", vertex_entry: "vs", entry: "fs",
         uses: [Color("target", Clear(0, 0, 0, 0))]),
    ],
)"#
    )
}

fn plan(src: &str) -> Result<Plan, Errors> {
    compile(&load_str(Path::new("t.ron"), src)?, &ParamSet::default())
}

#[test]
fn a_render_pass_blends_as_it_says() {
    let add = BlendComponent {
        src_factor: BlendFactor::One,
        dst_factor: BlendFactor::One,
        operation: BlendOperation::Add,
    };
    let blend_of = |kind: &str| {
        let plan = plan(&graph(kind, "rgba16float", "")).expect("compiles");
        assert!(matches!(
            plan.passes[0].kind,
            PassKind::Render { vertices: 3, .. }
        ));
        plan.passes[0].blend
    };
    assert_eq!(
        blend_of("Render(vertices: 3, blend: Additive)"),
        Some(BlendState {
            color: add,
            alpha: add
        })
    );
    assert_eq!(
        blend_of("Render(vertices: 3, blend: Alpha)"),
        Some(BlendState::ALPHA_BLENDING)
    );
    // Replace by default.
    assert_eq!(blend_of("Render(vertices: 3)"), None);
}

#[test]
fn blending_into_32_bit_floats_needs_the_feature() {
    for kind in [
        "Render(vertices: 3, blend: Additive)",
        "Draw(geometry: \"meshes\", blend: Alpha)",
    ] {
        let src = graph(kind, "rgba32float", "");
        let e = plan(&src).expect_err("not blendable");
        let (line, column) = pos(&src, "\"target\", Clear");
        let how = if kind.contains("Additive") {
            "Additive"
        } else {
            "Alpha"
        };
        assert_eq!(
            e.to_string(),
            format!(
                "t.ron:{line}:{column}: pass `draw` blends ({how}) into `target` (rgba32float): \
                 32-bit float formats blend only with the feature `float32_blendable` (add it \
                 to `features`)"
            )
        );
        plan(&graph(kind, "rgba32float", "\"float32_blendable\"")).expect("declared");
        // Without blending the format needs nothing.
        plan(&graph("Render(vertices: 3)", "rgba32float", "")).expect("replaces");
    }
}

#[test]
fn integer_targets_do_not_blend() {
    let src = graph(
        "Render(vertices: 3, blend: Additive)",
        "r32uint",
        "\"float32_blendable\"",
    );
    let e = plan(&src).expect_err("integers");
    assert!(
        e.to_string().ends_with(
            "pass `draw` blends (Additive) into `target` (r32uint): the format cannot be blended \
             (use `blend: Replace`)"
        ),
        "{e}"
    );
}
