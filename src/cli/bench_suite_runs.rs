//! A checked suite's runs: per size and scene path, every scene x profile x variant (the
//! brute-force references first) but those a skip pattern leaves out, each with a name that
//! is unique in the suite and safe as a file name.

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
                    let id = format!(
                        "{w}x{h}-{}-{}-{}-{}",
                        path.name(),
                        name,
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
    use crate::cli::bench_suite_file::cases_of;
    use std::path::Path;

    fn shipped(name: &str) -> (Suite, Vec<SuiteRun>) {
        let profiles = Path::new("graphs/profiles.ron");
        let suite = load_suite(name, Path::new("graphs/scenes"), profiles)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let runs = suite.runs(profiles).expect("runs");
        (suite, runs)
    }

    /// The runs of `runs` at `size` on `path`.
    fn count(runs: &[SuiteRun], suite: &Suite, size: [u32; 2], path: ScenePath) -> usize {
        runs.iter()
            .filter(|r| suite.groups[r.group].size == size && r.path == path)
            .count()
    }

    #[test]
    fn the_shipped_suites_expand_into_their_runs_with_skips_and_per_size_lists() {
        let (quick, runs) = shipped("quick");
        // 2 scenes x 3 variants: lavapipe on both paths, high_quality on the raster one.
        assert_eq!(runs.len(), 18);
        assert_eq!(count(&runs, &quick, [64, 36], ScenePath::Raster), 12);
        assert!(!runs
            .iter()
            .any(|r| r.profile == "high_quality" && r.path == ScenePath::Raycast));
        assert_eq!(
            runs[0].id,
            "64x36-raster-spot_colonnade-lavapipe-brute_force"
        );
        let (full, runs) = shipped("full");
        // 1280x720: 2 scenes x 4 variants x (3 profiles raster + 2 ray-cast); 2560x1600: the
        // colonnade, 2 profiles, raster only.
        assert_eq!(count(&runs, &full, [1280, 720], ScenePath::Raster), 24);
        assert_eq!(count(&runs, &full, [1280, 720], ScenePath::Raycast), 16);
        assert_eq!(count(&runs, &full, [2560, 1600], ScenePath::Raster), 8);
        assert_eq!(runs.len(), 48);
        let brute: Vec<&SuiteRun> = runs.iter().filter(|r| r.variant.brute_force).collect();
        assert_eq!(brute.len(), 12);
        let big = &full.groups[1];
        assert_eq!((big.warmup, big.truth_substeps, big.frames), (0, 1, 2));
        let mut ids: Vec<&str> = runs.iter().map(|r| r.id.as_str()).collect();
        ids.sort();
        ids.dedup();
        assert_eq!(ids.len(), runs.len(), "ids are unique");
        let stability = full.stability.expect("stability");
        // The colonnade's cases and the sun's, by default.
        assert!(stability.cases.iter().all(|c| c.scene != "point_room"));
        assert_eq!(
            stability.cases.len(),
            cases_of(&["spot_colonnade", "sun_occluders"]).len()
        );
    }

    #[test]
    fn file_names_keep_only_safe_characters() {
        assert_eq!(
            file_safe("64x36-raster-a-p minmax_build=1-v"),
            "64x36-raster-a-p_minmax_build_1-v"
        );
    }
}
