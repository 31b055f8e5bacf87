//! Passes grouped into the technique's stages, for per-stage timing (the slides' stage chart).
//! A pass names its stage in the graph file (`stage: "ray march"`); the plan carries the tag.

use epigraph_graph::plan::Plan;

/// The stages in frame order; every pass of the shipped graphs is tagged with one of them.
pub const STAGES: &[&str] = &[
    "scene",
    "point-light table",
    "coordinates",
    "refinement",
    "min/max trees",
    "ray march",
    "interpolation",
    "unwarp + fix-up",
    "unshadowed scattering",
    "froxel injection",
    "froxel reprojection",
    "froxel integration",
    "froxel apply",
    "upsample",
    "brute force",
    // Each further light's inscattering added to the output (and the black radiance).
    "lights",
    // A planet's atmosphere: its tables (built again only when what they read changes) and
    // the sky, sun and aerial perspective drawn from them.
    "atmosphere tables",
    "sky",
    "tonemap",
];

/// The stage a pass of `plan` belongs to: its tag when the tag is one of [`STAGES`], "other"
/// for an untagged pass, a pass tagged with a stage of its own, or a name the plan lacks.
pub fn stage_of<'a>(plan: &'a Plan, pass: &str) -> &'a str {
    plan.passes
        .iter()
        .find(|p| p.name == pass)
        .and_then(|p| p.stage.as_deref())
        .filter(|stage| STAGES.contains(stage))
        .unwrap_or("other")
}

/// The further light whose copy of the per-light pass sets a pass or resource of the frame
/// graph belongs to: `Some(k)` for the names under `light_{k}/` and `light_{k}_scatter/` (k
/// among the rendered lights, from 1) and for `shadow_map_{k}`, `None` for the frame's own
/// names, the first light's and the shared ones.
pub fn light_copy_of(name: &str) -> Option<usize> {
    if let Some(k) = name.strip_prefix("shadow_map_") {
        return k.parse().ok();
    }
    let rest = name.strip_prefix("light_")?;
    let digits = rest.bytes().take_while(u8::is_ascii_digit).count();
    let after = &rest[digits..];
    if digits == 0 || !(after.starts_with('/') || after.starts_with("_scatter/")) {
        return None;
    }
    rest[..digits].parse().ok()
}
