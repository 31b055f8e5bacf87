//! Views of a texture's mips and layers: a mip chain compiles into ordered passes with the
//! ranges written, and every misuse is an error at the view or the name that caused it.

mod common;

use common::pos;
use epigraph_graph::plan::{Access, Plan, Subresource};
use epigraph_graph::{compile, load_str, ParamSet};
use std::path::Path;

/// A pyramid of four mips, each level built from the one above by a repeated pass.
const CHAIN: &str = r#"(
    version: 1,
    params: { "size": 64, "levels": 4 },
    textures: [
        (name: "pyr", format: "rgba16float", width: "size", height: "size", mips: "levels"),
        (name: "layered", format: "rgba16float", width: 8, height: 8, layers: 3),
        (name: "volume", format: "rgba16float", width: 8, height: 8, depth: 4, dimension: D3),
    ],
    buffers: [(name: "buf", size: 64)],
    imports: ["layered", "volume", "buf"],
    exports: ["pyr"],
    passes: [
        (name: "base", kind: Compute(dispatch: Threads("size", "size", 1)), shader: "s.wgsl",
         entry: "base", uses: [StorageWrite("pyr")]),
        (name: "level_{l}", repeat: (index: "l", from: 1, to: 7),
         kind: Compute(dispatch: Groups(1, 1, 1)),
         shader: "s.wgsl", entry: "down",
         uses: [Filtered("pyr", (mip: "l - 1", binding: "finer")),
                StorageWrite("pyr", (mip: "l", binding: "coarser"))],
         enabled_if: "l < levels"),
    ],
)"#;

fn plan(src: &str) -> Result<Plan, Vec<(u32, u32, String)>> {
    load_str(Path::new("t.ron"), src)
        .and_then(|d| compile(&d, &ParamSet::default()))
        .map_err(|e| {
            e.list()
                .iter()
                .map(|e| (e.location.line, e.location.column, e.message.clone()))
                .collect()
        })
}

/// The one error of `src`, with the chain's level passes replaced by `passes`.
fn one_error(passes: &str) -> ((u32, u32, String), String) {
    let start = CHAIN
        .find("        (name: \"level_{l}\"")
        .expect("level pass");
    let end = CHAIN.rfind("    ],\n)").expect("passes end");
    let src = format!("{}{passes}\n{}", &CHAIN[..start], &CHAIN[end..]);
    let errors = plan(&src).expect_err("expected an error");
    assert_eq!(errors.len(), 1, "{errors:#?}");
    (errors[0].clone(), src)
}

fn pass_with(uses: &str) -> String {
    format!(
        r#"        (name: "p", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "s.wgsl",
         entry: "p", uses: [{uses}]),"#
    )
}

#[test]
fn a_mip_chain_reads_one_level_and_writes_the_next() {
    let plan = plan(CHAIN).expect("compiles");
    let names: Vec<&str> = plan.passes.iter().map(|p| p.name.as_str()).collect();
    // Levels past the texture's four mips are culled before their views are evaluated.
    assert_eq!(names, ["base", "level_1", "level_2", "level_3"]);
    for (l, pass) in plan.passes.iter().enumerate().skip(1) {
        let l = l as u32;
        let [finer, coarser] = &pass.uses[..] else {
            panic!("{pass:?}");
        };
        assert_eq!(
            (finer.local_name.as_str(), finer.access),
            ("finer", Access::Filtered)
        );
        let one = |mip| Subresource {
            base_mip: mip,
            mips: 1,
            base_layer: 0,
            layers: 1,
        };
        assert_eq!(finer.view, Some(one(l - 1)));
        assert_eq!(coarser.local_name, "coarser");
        assert_eq!(coarser.view, Some(one(l)));
    }
    assert_eq!(plan.passes[0].uses[0].view, None);
}

#[test]
fn sampling_defaults_to_every_mip_and_layer_from_the_first() {
    let src = CHAIN.replace(
        "uses: [StorageWrite(\"pyr\")]),",
        "uses: [StorageWrite(\"pyr\"), Sampled(\"layered\", (layer: 1, binding: \"one\")),
                Sampled(\"layered\", (mip: 0, layer: 1, layers: 2, binding: \"two\")),
                Sampled(\"volume\", ())]),",
    );
    let plan = plan(&src).expect("compiles");
    let views: Vec<Option<Subresource>> = plan.passes[0].uses.iter().map(|u| u.view).collect();
    let view = |base_layer, layers| Subresource {
        base_mip: 0,
        mips: 1,
        base_layer,
        layers,
    };
    assert_eq!(
        views,
        [None, Some(view(1, 1)), Some(view(1, 2)), Some(view(0, 1))]
    );
}

#[test]
fn overlapping_views_that_write_are_one_access_too_many() {
    let (error, src) = one_error(&pass_with(
        r#"Filtered("pyr", (mip: 0, mips: 2, binding: "a")), StorageWrite("pyr", (mip: 1, binding: "b"))"#,
    ));
    let second = pos(&src, r#""pyr", (mip: 1"#);
    assert_eq!((error.0, error.1), second);
    let first = pos(&src, r#""pyr", (mip: 0"#);
    assert_eq!(
        error.2,
        format!(
            "pass `p` uses `pyr` twice (first at {}:{}); one access per resource and pass, \
             unless each names a view and the views share no mip of a layer",
            first.0, first.1
        )
    );
}

#[test]
fn one_view_and_one_whole_access_overlap() {
    let (error, _) = one_error(&pass_with(
        r#"Sampled("pyr", (mip: 2, binding: "a")), StorageWrite("pyr")"#,
    ));
    assert!(
        error.2.starts_with("pass `p` uses `pyr` twice"),
        "{error:?}"
    );
}

#[test]
fn a_view_past_the_last_mip_points_at_the_view() {
    let (error, src) = one_error(&pass_with(r#"StorageWrite("pyr", (mip: "levels"))"#));
    assert_eq!((error.0, error.1), pos(&src, "(mip: \"levels\")"));
    assert_eq!(
        error.2,
        "view of `pyr` in pass `p`: mips 4..5 are past the texture's 4"
    );
}

#[test]
fn storage_sees_one_mip() {
    let (error, _) = one_error(&pass_with(r#"StorageWrite("pyr", (mip: 0, mips: 2))"#));
    assert_eq!(
        error.2,
        "view of `pyr` in pass `p`: StorageWrite access sees one mip, not 2"
    );
}

#[test]
fn a_fractional_mip_points_inside_the_expression() {
    let (error, src) = one_error(&pass_with(r#"Sampled("pyr", (mip: "levels / 3"))"#));
    assert_eq!((error.0, error.1), pos(&src, "levels / 3"));
    assert!(
        error
            .2
            .starts_with("view of `pyr` in pass `p`: mip `levels / 3` gives 1.333"),
        "{error:?}"
    );
}

#[test]
fn a_volume_has_no_layers() {
    let (error, _) = one_error(&pass_with(r#"Sampled("volume", (layer: 1))"#));
    assert_eq!(
        error.2,
        "pass `p`: `volume` is 3D; its slices are not layers (name mips only)"
    );
}

#[test]
fn a_buffer_has_no_mips() {
    let (error, src) = one_error(&pass_with(r#"StorageRead("buf", (mip: 0))"#));
    assert_eq!((error.0, error.1), pos(&src, "(mip: 0)"));
    assert_eq!(
        error.2,
        "pass `p`: `buf` is a buffer; only textures have mips and layers"
    );
}

#[test]
fn two_views_need_two_bindings() {
    let (error, src) = one_error(&pass_with(
        r#"Sampled("pyr", (mip: 0)), StorageWrite("pyr", (mip: 1))"#,
    ));
    let first = pos(&src, r#""pyr", (mip: 0"#);
    assert_eq!(
        error.2,
        format!(
            "pass `p` binds two accesses to the WGSL global `pyr` (first at {}:{}); give one \
             view its own `binding`",
            first.0, first.1
        )
    );
}

#[test]
fn an_attachment_is_the_size_of_its_mip() {
    let draw = |mip: u32, other: &str| {
        format!(
            r#"        (name: "p", kind: Fullscreen, shader: "s.wgsl", entry: "p",
         uses: [Color("pyr", Load, (mip: {mip})), Color("{other}", Clear(0, 0, 0, 0))]),"#
        )
    };
    let with_half = |passes: &str| {
        let src = CHAIN
            .replace(
                "mips: \"levels\"),",
                "mips: \"levels\"),\n        (name: \"half\", format: \"rgba16float\", width: 32, height: 32),",
            )
            .replace("exports: [\"pyr\"]", "exports: [\"pyr\", \"half\"]");
        let start = src
            .find("        (name: \"level_{l}\"")
            .expect("level pass");
        let end = src.rfind("    ],\n)").expect("passes end");
        format!("{}{passes}\n{}", &src[..start], &src[end..])
    };
    plan(&with_half(&draw(1, "half"))).expect("mip 1 of 64 is 32");
    let errors = plan(&with_half(&draw(0, "half"))).expect_err("mip 0 is 64");
    assert_eq!(errors.len(), 1, "{errors:#?}");
    assert_eq!(
        errors[0].2,
        "pass `p`: attachment `half` is 32x32 but `pyr` is 64x64; attachments of a pass must have one size"
    );
}

#[test]
fn a_uniform_block_takes_no_view() {
    let src = CHAIN.replace(
        "uses: [StorageWrite(\"pyr\")]),",
        "uses: [StorageWrite(\"pyr\"), Uniform(\"u\", (mip: 0))]),",
    );
    let errors = plan(&src).expect_err("a RON error");
    assert_eq!(errors.len(), 1, "{errors:#?}");
    assert!(
        errors[0]
            .2
            .contains("a uniform block takes only its name (it has no mips or layers)"),
        "{errors:#?}"
    );
}
