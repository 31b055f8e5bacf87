//! Technique memory per quality profile against the slides' budgets (88 MB at 2560 x 1600,
//! 5.5 MB on a small GPU), in MiB as the slides' MB are, and against per-resource arithmetic.

use epigraph_graph::accounting::Accounting;
use epigraph_graph::plan::Plan;
use epigraph_graph::{load_and_compile, ParamSet};
use std::path::{Path, PathBuf};

mod epipolar_bytes;

use epipolar_bytes::{aliased_arena_bytes, buffer_bytes, texture_bytes, total, without, Extents};

const MIB: f64 = (1u64 << 20) as f64;

fn root(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

fn compile(graph: &str, set: &ParamSet) -> Plan {
    load_and_compile(&root(graph), set).unwrap_or_else(|e| panic!("{graph}:\n{e}"))
}

fn profile(name: &str) -> ParamSet {
    ParamSet::profile(&root("../../graphs/profiles.ron"), name).unwrap_or_else(|e| panic!("{e}"))
}

fn param(plan: &Plan, name: &str) -> u64 {
    plan.params[name] as u64
}

fn bytes_of(plan: &Plan, name: &str) -> u64 {
    let resource = plan.resource(name);
    resource
        .unwrap_or_else(|| panic!("no resource `{name}`"))
        .bytes
}

#[test]
fn gdc_sample_formats_reproduce_the_slides_88_mb() {
    let plan = compile("tests/graphs/gdc2013_formats.ron", &ParamSet::default());
    let (w, h, s, n, r) = (2560u64, 1600u64, 1024u64, 1024u64, 4096u64);
    // D24S8 stencils count 4 bytes, RG16UINT sources 4, RG16F min/max 4, RGBA16F 8.
    let per_sample = 8 + 4 + 4 + 4 + 8 + 8;
    let slides_sum = per_sample * n * s + 2 * 4 * r * s + 512 * 512 * 16 + w * h * 4;
    assert_eq!(slides_sum as f64 / MIB, 87.625);
    // The slice end points and slice UV (S x 16 bytes each) are in the report too.
    let report = plan.memory.requested_bytes;
    assert_eq!(report, slides_sum + 2 * s * 16);
    assert_eq!((report as f64 / MIB).round(), 88.0);
    // Nothing here shares a descriptor and a free interval: aliasing saves nothing.
    assert_eq!(plan.memory.allocated_bytes, report);
    // The host's side: back buffer + depth 31.25 MiB, shadow map 64 MiB, camera z 15.625.
    let host = bytes_of(&plan, "back_buffer") + bytes_of(&plan, "camera_depth");
    assert_eq!(host as f64 / MIB, 31.25);
    assert_eq!(bytes_of(&plan, "shadow_map") as f64 / MIB, 64.0);
    // No pass here reads the depth buffer, so only back buffer, shadow map and z are bound.
    let bound = bytes_of(&plan, "back_buffer") + (64 << 20) + w * h * 4;
    assert_eq!(plan.memory.imported_bytes, bound);
    // The accounting rule finds the same figure in this graph.
    let technique = Accounting::slides().technique(&plan);
    assert_eq!(technique.requested_bytes, report);
}

#[test]
fn high_quality_at_2560x1600_fits_the_slides_88_mb() {
    let set = profile("high_quality")
        .with("screen.w", 2560.0)
        .with("screen.h", 1600.0);
    let plan = compile("../../graphs/epipolar.ron", &set);
    assert_eq!(param(&plan, "shadow.size"), 4096);
    let t = Accounting::slides().technique(&plan);
    let mib = t.requested_bytes as f64 / MIB;
    println!(
        "high_quality 2560x1600: {mib:.3} MiB, {:.3} MiB aliased",
        t.allocated_bytes as f64 / MIB
    );
    assert!(mib <= 88.0, "{mib} MiB");
    assert!(t.allocated_bytes <= t.requested_bytes);
}

#[test]
fn low_at_1280x720_fits_the_slides_mobile_5_5_mb() {
    let set = profile("low")
        .with("screen.w", 1280.0)
        .with("screen.h", 720.0);
    let plan = compile("../../graphs/epipolar.ron", &set);
    assert_eq!(param(&plan, "shadow.size"), 1024);
    let t = Accounting::slides().technique(&plan);
    let mib = t.requested_bytes as f64 / MIB;
    println!(
        "low 1280x720: {mib:.3} MiB, {:.3} MiB aliased",
        t.allocated_bytes as f64 / MIB
    );
    assert!(mib <= 5.5, "{mib} MiB");
}

/// The resources the slides' rule counts in `epipolar.ron` (not the host's frame-sized
/// `scattered` and `camera_z`), with their bytes from the shared table.
fn expected_resources(extents: Extents) -> Vec<(&'static str, u64)> {
    let textures = without(texture_bytes(extents), &["scattered", "camera_z"]);
    textures.into_iter().chain(buffer_bytes(extents)).collect()
}

#[test]
fn every_profile_equals_an_independent_byte_sum_with_and_without_aliasing() {
    let profiles = [
        "high_quality",
        "balanced",
        "high_performance",
        "low",
        "gdc2013_high",
        "lavapipe",
    ];
    let rule = Accounting::slides();
    for name in profiles {
        let plan = compile("../../graphs/epipolar.ron", &profile(name));
        let t = rule.technique(&plan);
        let got: Vec<(&str, u64)> = t
            .resources
            .iter()
            .map(|(id, bytes)| (plan.resources[id.0 as usize].name.as_str(), *bytes))
            .collect();
        let extents = Extents::of(&plan);
        let mut want = expected_resources(extents);
        want.sort();
        let mut got_sorted = got.clone();
        got_sorted.sort();
        assert_eq!(got_sorted, want, "{name}");
        assert_eq!(t.requested_bytes, total(&want), "{name}");
        // With aliasing: each counted texture in its own slot, the table imported, and the
        // arena's blocks shared by the march and fix-up phases.
        let textures = without(texture_bytes(extents), &["scattered", "camera_z"]);
        let aliased = total(&textures) + aliased_arena_bytes(extents);
        assert_eq!(t.allocated_bytes, aliased, "{name}");
    }
}

#[test]
fn the_host_frame_graph_counts_the_same_technique_memory() {
    // frame.ron builds the table itself (a history texture) and renders the scene into
    // textures of its own; the rule leaves those out, so the figure is epipolar.ron's.
    let rule = Accounting::slides();
    for name in ["high_quality", "low"] {
        let set = profile(name);
        let host = rule.technique(&compile("../../graphs/frame.ron", &set));
        let alone = rule.technique(&compile("../../graphs/epipolar.ron", &set));
        assert_eq!(host.requested_bytes, alone.requested_bytes, "{name}");
        assert_eq!(host.resources.len(), alone.resources.len(), "{name}");
    }
}
