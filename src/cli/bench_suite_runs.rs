//! A checked suite's runs: per size and scene path, every scene x profile x variant (the
//! brute-force references first) but those a skip pattern leaves out, each with a name that
//! is unique in the suite and safe as a file name.

use super::bench_lights::scene_tag;
use super::bench_select::{plan_runs, profile_namespaces};
use super::bench_suite::{ScenePath, Suite};
use epigraph_frame::Variant;
use epigraph_scene::Scene;
use std::path::Path;

/// Runs left out: those matching every field given.
#[derive(Debug, Clone)]
pub struct Skip {
    /// Scene name.
    pub scene: Option<String>,
    /// Profile name.
    pub profile: Option<String>,
    /// Size.
    pub size: Option<[u32; 2]>,
    /// Scene path.
    pub path: Option<ScenePath>,
}

impl Skip {
    /// Whether the run of `scene` at `profile`, `size` and `path` is left out.
    fn matches(&self, scene: &str, profile: &str, size: [u32; 2], path: ScenePath) -> bool {
        self.scene.as_deref().is_none_or(|s| s == scene)
            && self.profile.as_deref().is_none_or(|p| p == profile)
            && self.size.is_none_or(|s| s == size)
            && self.path.is_none_or(|p| p == path)
    }
}

/// One run of a suite.
#[derive(Debug, Clone)]
pub struct SuiteRun {
    /// A name unique in the suite, safe as a file name.
    pub id: String,
    /// Index into [`Suite::groups`].
    pub group: usize,
    /// Index into [`Suite::scenes`].
    pub scene: usize,
    /// Profile name.
    pub profile: String,
    /// The variant.
    pub variant: &'static Variant,
    /// The scene path.
    pub path: ScenePath,
}

impl Suite {
    /// Every run: per size, per scene path, every scene x profile x variant with the
    /// brute-force references first (`bench`'s rule: a profile of one method's parameters
    /// runs that method alone).
    pub fn runs(&self, profiles_file: &Path) -> Result<Vec<SuiteRun>, String> {
        let namespaces = profile_namespaces(profiles_file)?;
        let mut runs = Vec::new();
        for (g, group) in self.groups.iter().enumerate() {
            let scenes: Vec<&Scene> = group.scenes.iter().map(|&s| &self.scenes[s].1).collect();
            for &path in &group.paths {
                for run in plan_runs(&scenes, &group.profiles, &group.variants, &namespaces) {
                    let scene = group.scenes[run.scene];
                    let name = &self.scenes[scene].0;
                    if self
                        .skip
                        .iter()
                        .any(|s| s.matches(name, &run.profile, group.size, path))
                    {
                        continue;
                    }
                    let [w, h] = group.size;
                    let axis = !self.light_counts.is_empty();
                    let id = format!(
                        "{w}x{h}-{}-{}-{}-{}",
                        path.name(),
                        scene_tag(name, &self.scenes[scene].1, axis),
                        run.profile,
                        run.variant.name
                    );
                    runs.push(SuiteRun {
                        id: file_safe(&id),
                        group: g,
                        scene,
                        profile: run.profile,
                        variant: run.variant,
                        path,
                    });
                }
            }
        }
        Ok(runs)
    }
}

/// `text` with every character but ASCII letters, digits, `-`, `_` and `.` as `_`.
fn file_safe(text: &str) -> String {
    text.chars()
        .map(|c| match c {
            'a'..='z' | 'A'..='Z' | '0'..='9' | '-' | '_' | '.' => c,
            _ => '_',
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::bench_suite::load_suite;
    use std::path::Path;

    const PROFILES: &str = "graphs/profiles.ron";

    fn expand(file: &Path) -> (Suite, Vec<SuiteRun>) {
        let suite = load_suite(
            file.to_str().unwrap(),
            Path::new("graphs/scenes"),
            Path::new(PROFILES),
        )
        .unwrap_or_else(|e| panic!("{e}"));
        let runs = suite.runs(Path::new(PROFILES)).expect("runs");
        (suite, runs)
    }

    /// The runs at `size` on `path`.
    fn count(runs: &[SuiteRun], suite: &Suite, size: [u32; 2], path: ScenePath) -> usize {
        runs.iter()
            .filter(|r| suite.groups[r.group].size == size && r.path == path)
            .count()
    }

    #[test]
    fn a_suite_expands_per_size_and_path_with_references_skips_and_method_profiles() {
        let file = std::env::temp_dir().join(format!("epigraph-suite-{}.ron", std::process::id()));
        let text = r#"(
            version: 1,
            scenes: ["spot_colonnade", "sun_occluders"],
            variants: ["epipolar", "froxel"],
            profiles: ["lavapipe", "high_quality", "froxel_16x64"],
            sizes: ["32x18", "64x36"],
            skip: [
                (profile: "high_quality", scene_path: "raycast"),
                (scene: "sun_occluders", size: "32x18", profile: "lavapipe"),
            ],
            per_size: { "64x36": (scenes: ["spot_colonnade"], scene_paths: ["raster"]) },
        )"#;
        std::fs::write(&file, text).expect("suite");
        let (suite, runs) = expand(&file);
        std::fs::remove_file(&file).expect("remove");
        // Per scene and profile: the brute force, epipolar and froxel; froxel_16x64 sets only
        // the froxel grid's parameters, so the froxel grid and its reference alone.
        let per_scene = |profiles: &[&str]| {
            profiles
                .iter()
                .map(|p| if *p == "froxel_16x64" { 2 } else { 3 })
                .sum::<usize>()
        };
        let all = ["lavapipe", "high_quality", "froxel_16x64"];
        let raster = per_scene(&all) + per_scene(&all[1..]);
        let raycast = per_scene(&["lavapipe", "froxel_16x64"]) + per_scene(&["froxel_16x64"]);
        assert_eq!((raster, raycast), (13, 7));
        assert_eq!(count(&runs, &suite, [32, 18], ScenePath::Raster), raster);
        assert_eq!(count(&runs, &suite, [32, 18], ScenePath::Raycast), raycast);
        assert_eq!(
            count(&runs, &suite, [64, 36], ScenePath::Raster),
            per_scene(&all)
        );
        assert_eq!(count(&runs, &suite, [64, 36], ScenePath::Raycast), 0);
        assert_eq!(runs.len(), 28);
        assert_eq!(
            runs[0].id,
            "32x18-raster-spot_colonnade-lavapipe-brute_force"
        );
        assert_eq!(runs[1].id, "32x18-raster-spot_colonnade-lavapipe-epipolar");
        assert!(!runs
            .iter()
            .any(|r| r.profile == "froxel_16x64" && r.variant.name == "epipolar"));
        assert!(!runs
            .iter()
            .any(|r| suite.scenes[r.scene].0 == "sun_occluders"
                && suite.groups[r.group].size == [64, 36]));
    }

    #[test]
    fn the_shipped_suites_expand_into_unique_runs_each_with_its_reference() {
        for name in ["quick", "full", "several_lights"] {
            let (suite, runs) = expand(&Path::new("graphs/suites").join(format!("{name}.ron")));
            assert!(!runs.is_empty(), "{name}");
            let mut ids: Vec<&str> = runs.iter().map(|r| r.id.as_str()).collect();
            ids.sort();
            ids.dedup();
            assert_eq!(ids.len(), runs.len(), "{name}: ids are unique");
            for run in &runs {
                let reference = run.variant.reference();
                let found = runs.iter().any(|b| {
                    b.variant == reference
                        && (b.group, b.scene, b.path) == (run.group, run.scene, run.path)
                        && b.profile == run.profile
                });
                assert!(found, "{name}: {} has no reference", run.id);
            }
            assert_eq!(
                suite.stability.is_some(),
                name != "several_lights",
                "{name}"
            );
        }
    }

    #[test]
    fn file_names_keep_only_safe_characters() {
        assert_eq!(
            file_safe("64x36-raster-a-p minmax_build=1-v"),
            "64x36-raster-a-p_minmax_build_1-v"
        );
    }
}
