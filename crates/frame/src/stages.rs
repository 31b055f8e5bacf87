//! Passes grouped into the technique's stages, for per-stage timing (the slides' stage chart).

/// The stages in frame order; [`stage_of`] maps every pass of `graphs/frame.ron` to one.
pub const STAGES: &[&str] = &[
    "scene",
    "point-light table",
    "coordinates",
    "refinement",
    "min/max trees",
    "ray march",
    "interpolation",
    "unwarp + fix-up",
    "brute force",
    "tonemap",
];

/// The stage a pass belongs to, by its name (subgraph prefix ignored); "other" for passes
/// this table does not know.
pub fn stage_of(pass: &str) -> &'static str {
    let local = pass.rsplit('/').next().unwrap_or(pass);
    let starts = |p: &str| local.starts_with(p);
    if matches!(local, "shadow_map" | "light_color" | "camera") {
        "scene"
    } else if local == "point_light_table" {
        "point-light table"
    } else if matches!(local, "reconstruct_z" | "slice_end_points" | "coordinates") {
        "coordinates"
    } else if matches!(local, "refine" | "clear_march_args" | "mark_ray_march") {
        "refinement"
    } else if local == "slice_uv" || starts("min_max_") {
        "min/max trees"
    } else if starts("ray_march_") {
        "ray march"
    } else if local == "interpolate" {
        "interpolation"
    } else if matches!(local, "unwarp" | "clear_fixup_args") || starts("fixup_") {
        "unwarp + fix-up"
    } else if starts("brute_force_") {
        "brute force"
    } else if starts("tonemap") {
        "tonemap"
    } else {
        "other"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_passes_map_to_their_stages() {
        let cases = [
            ("shadow_map", "scene"),
            ("scatter/reconstruct_z", "coordinates"),
            ("scatter/mark_ray_march", "refinement"),
            ("scatter/min_max_levels", "min/max trees"),
            ("scatter/ray_march_point_trees", "ray march"),
            ("scatter/fixup_directional_colored", "unwarp + fix-up"),
            ("brute/brute_force_point", "brute force"),
            ("tonemap_brute_force", "tonemap"),
            ("blur", "other"),
        ];
        for (pass, stage) in cases {
            assert_eq!(stage_of(pass), stage, "{pass}");
            assert!(stage == "other" || STAGES.contains(&stage));
        }
    }
}
