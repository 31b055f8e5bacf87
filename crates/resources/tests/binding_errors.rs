//! Every kind of binding mismatch produces its error, naming graph file, pass, shader and
//! binding; all of them come back from one `Executor::new`.
//!
//! What each test checks:
//! - `every_binding_mismatch_is_reported_with_its_names`: 15 errors from one graph: undeclared,
//!   unused, access, sample type, view dimension, storage format, storage access, sampler kind,
//!   unknown sampler, buffer access, buffer size, uniform kind, uniform size conflict between
//!   passes, entry point, WGSL parse error at `mm_parse.wgsl:4:18`

mod common;

use common::{bare_gpu, plan, shader_root};
use epigraph_resources::Executor;

#[test]
fn every_binding_mismatch_is_reported_with_its_names() {
    let plan = plan("mismatch.ron", &[]);
    let gpu = bare_gpu();
    let err = Executor::new(&gpu, &plan, &shader_root()).unwrap_err();
    let errors: Vec<String> = err.load_errors().iter().map(|e| e.to_string()).collect();
    let text = errors.join("\n");
    eprintln!("{text}");
    let expect = |pass: &str, binding: &str, problem: &str| {
        let hit = errors.iter().find(|e| {
            e.contains(&format!(
                "pass `{pass}`, shader `mm_{pass}.wgsl`, binding `{binding}`: "
            )) && e.contains(problem)
                && e.contains("tests/graphs/mismatch.ron:")
        });
        assert!(
            hit.is_some(),
            "no error for pass {pass} / {binding} / {problem:?} in\n{text}"
        );
    };
    expect("undeclared", "extra", "the shader uses a sampled texture (2d, Float) (declared at mm_undeclared.wgsl:1) that the pass does not declare");
    expect(
        "unused",
        "src",
        "the pass declares Sampled access but the shader's entry points do not use it",
    );
    expect("access", "src", "the pass declares StorageRead access to a texture but the shader declares a sampled texture (2d, Float)");
    expect(
        "sample_type",
        "src_u",
        "format R32Uint cannot be read as a sampled texture (2d, Float)",
    );
    expect(
        "view_dim",
        "layered",
        "a 2d texture with 4 layers cannot be viewed as texture_2d",
    );
    expect(
        "storage_format",
        "out_f",
        "the resource's format is Rgba16Float but the shader's storage texture is Rgba8Unorm",
    );
    expect("storage_access", "out_g", "the pass declares StorageWrite access to a texture but the shader declares a storage texture (2d, R32Float, ReadWrite)");
    expect(
        "sampler_kind",
        "shadow_compare",
        "`shadow_compare` is the built-in comparison sampler but the shader declares a sampler",
    );
    expect(
        "unknown_sampler",
        "my_sampler",
        "not a built-in sampler (linear_clamp, point_clamp, shadow_compare)",
    );
    expect("buffer_access", "buf", "the pass declares StorageRead access to a buffer but the shader declares a read-write storage buffer");
    expect(
        "buffer_small",
        "small",
        "the buffer has 16 bytes but the shader's type needs 64",
    );
    expect(
        "uniform_kind",
        "blk",
        "the pass declares a uniform block but the shader declares a read-only storage buffer",
    );
    assert!(
        errors.iter().any(|e| e.contains(
            "pass `entry`, shader `mm_entry.wgsl`: no entry point `nope` (the shader has: main)"
        )),
        "{text}"
    );
    assert!(
        errors
            .iter()
            .any(|e| e
                .contains("pass `parse`: mm_parse.wgsl:4:18: expected expression, found \";\"")),
        "{text}"
    );
    assert!(
        errors.iter().any(|e| e.contains(
            "pass `conflict_b`: uniform block `blk2` is 16 bytes in `conflict_a` but 32 bytes in `conflict_b`"
        )),
        "{text}"
    );
    assert_eq!(errors.len(), 15, "{text}");
    // The position is the use's: where the compiler located the name in `Sampled("src")`.
    let ron = std::fs::read_to_string(common::graph_path("mismatch.ron")).unwrap();
    let (line, src) = ron
        .lines()
        .enumerate()
        .find(|(_, l)| l.contains("\"unused\""))
        .unwrap();
    let column = src.find("Sampled(\"src\")").unwrap() + "Sampled(".len() + 1;
    let at = format!("mismatch.ron:{}:{column}: pass `unused`", line + 1);
    assert!(errors.iter().any(|e| e.contains(&at)), "{at} in\n{text}");
}
