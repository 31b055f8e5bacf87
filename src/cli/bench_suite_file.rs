//! The text of a suite file as RON gives it, and the checks of its values, each problem at
//! the `file:line:column` of the value (`bench_suite` turns the checked values into a suite).

use super::bench_measure::Clock;
use super::bench_suite::{Budget, ScenePath, StabilitySpec};
use super::bench_suite_runs::Skip;
use clap::ValueEnum;
use epigraph_frame::stability::{Case, CASES};
use epigraph_frame::Variant;
use epigraph_graph::source::{PathSeg, SourceMap};
use epigraph_graph::ParamSet;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// A suite file (docs/cli.md, "bench --suite").
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuiteFile {
    /// Format version: 1.
    pub version: u32,
    /// Scene names (files in the scene folder without `.ron`).
    pub scenes: Vec<String>,
    /// Variant names.
    pub variants: Vec<String>,
    /// Profile names.
    pub profiles: Vec<String>,
    /// Screen sizes `WxH`; every selection runs at each.
    pub sizes: Vec<String>,
    /// Light counts: every scene runs with its first N lights for each (all without).
    #[serde(default)]
    pub light_counts: Vec<usize>,
    /// `raster` and/or `raycast`.
    #[serde(default = "both_paths")]
    pub scene_paths: Vec<String>,
    /// Timed frames per run.
    #[serde(default = "two")]
    pub frames: usize,
    /// Untimed frames first.
    #[serde(default = "one")]
    pub warmup: usize,
    /// `timestamps` or `isolated`.
    #[serde(default = "timestamps")]
    pub clock: String,
    /// `name=value` overrides for every run, as `--set` takes them.
    #[serde(default)]
    pub set: Vec<String>,
    /// Shadow-map size of the ground truth.
    #[serde(default = "truth_shadow")]
    pub truth_shadow: u32,
    /// March steps per shadow-map texel of the ground truth (1 or 2).
    #[serde(default = "two_u32")]
    pub truth_substeps: u32,
    /// What differs at one size, by the size's text in `sizes`.
    #[serde(default)]
    pub per_size: BTreeMap<String, AtSize>,
    /// Technique-memory budgets.
    #[serde(default)]
    pub memory_budgets: Vec<BudgetFile>,
    /// Stability cases to run.
    #[serde(default)]
    pub stability: Option<StabilityFile>,
    /// Scene x profile x size x scene path combinations left out.
    #[serde(default)]
    pub skip: Vec<SkipFile>,
}

fn both_paths() -> Vec<String> {
    vec!["raster".to_owned(), "raycast".to_owned()]
}
fn one() -> usize {
    1
}
fn two() -> usize {
    2
}
fn two_u32() -> u32 {
    2
}
fn timestamps() -> String {
    "timestamps".to_owned()
}
fn truth_shadow() -> u32 {
    4096
}

/// The lists and settings one size replaces.
#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct AtSize {
    /// Scenes at this size.
    pub scenes: Option<Vec<String>>,
    /// Variants at this size.
    pub variants: Option<Vec<String>>,
    /// Profiles at this size.
    pub profiles: Option<Vec<String>>,
    /// Scene paths at this size.
    pub scene_paths: Option<Vec<String>>,
    /// Timed frames at this size.
    pub frames: Option<usize>,
    /// Warm-up frames at this size.
    pub warmup: Option<usize>,
    /// The ground truth's shadow map at this size.
    pub truth_shadow: Option<u32>,
    /// The ground truth's steps per texel at this size.
    pub truth_substeps: Option<u32>,
}

/// `(profile: "high_quality", size: "2560x1600", mib: 88.0, note: "...")`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BudgetFile {
    profile: String,
    size: String,
    mib: f64,
    #[serde(default)]
    note: String,
}

/// `(size: "48x27", positions: 2, profile: "lavapipe", variants: [...], cases: [...])`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StabilityFile {
    size: String,
    #[serde(default = "two")]
    positions: usize,
    profile: String,
    variants: Vec<String>,
    /// Default: every case whose scene the suite runs.
    #[serde(default)]
    cases: Vec<String>,
}

/// `(profile: "high_quality", scene_path: "raycast")`: the runs matching every field given
/// are left out (whole scene x profile x size x path groups, so references stay).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SkipFile {
    scene: Option<String>,
    profile: Option<String>,
    size: Option<String>,
    scene_path: Option<String>,
}

/// The path of `field` in entry `i` of the list `list`.
fn entry(list: &str, i: usize, field: &str) -> Vec<PathSeg> {
    vec![
        PathSeg::field(list),
        PathSeg::Index(i),
        PathSeg::field(field),
    ]
}

/// Collects the problems of one suite file, each at its value's position.
pub struct Checker<'a> {
    file: &'a Path,
    map: &'a SourceMap,
    errors: Vec<String>,
}

impl<'a> Checker<'a> {
    /// A checker of `file`, whose value positions are `map`'s.
    pub fn new(file: &'a Path, map: &'a SourceMap) -> Self {
        Checker {
            file,
            map,
            errors: Vec::new(),
        }
    }

    /// A problem at the value at `path` (or its nearest written parent).
    pub fn at(&mut self, path: &[PathSeg], message: &str) {
        let (line, column) = self.map.locate_nearest(path);
        let file = self.file.display();
        self.errors
            .push(format!("{file}:{line}:{column}: {message}"));
    }

    /// A problem already positioned (in a scene file).
    pub fn push(&mut self, message: String) {
        self.errors.push(message);
    }

    /// Every problem, one a line, or `Ok`.
    pub fn finish(self) -> Result<(), String> {
        match self.errors.is_empty() {
            true => Ok(()),
            false => Err(self.errors.join("\n")),
        }
    }

    /// `WxH` with two positive whole numbers.
    pub fn size(&mut self, path: &[PathSeg], text: &str) -> Option<[u32; 2]> {
        let parsed = text
            .split_once('x')
            .and_then(|(w, h)| Some([w.trim().parse().ok()?, h.trim().parse().ok()?]))
            .filter(|[w, h]: &[u32; 2]| *w > 0 && *h > 0);
        if parsed.is_none() {
            self.at(path, &format!("`{text}`: expected WxH, e.g. 1280x720"));
        }
        parsed
    }

    /// A list that must hold something.
    pub fn not_empty(&mut self, path: &[PathSeg], len: usize) {
        if len == 0 {
            self.at(path, "expected at least one entry");
        }
    }

    /// A list without repeats.
    pub fn unique(&mut self, path: &[PathSeg], list: &[String]) {
        for (i, name) in list.iter().enumerate() {
            if list[..i].contains(name) {
                let seg = [path, &[PathSeg::Index(i)]].concat();
                self.at(&seg, &format!("`{name}` is listed twice"));
            }
        }
    }

    /// A count of at least `least`.
    pub fn at_least(&mut self, path: &[PathSeg], value: usize, least: usize) {
        if value < least {
            self.at(path, &format!("must be at least {least}"));
        }
    }

    /// `timestamps` or `isolated`.
    pub fn clock(&mut self, text: &str) -> Clock {
        Clock::from_str(text, false).unwrap_or_else(|_| {
            let seg = [PathSeg::field("clock")];
            self.at(&seg, &format!("`{text}`: expected timestamps or isolated"));
            Clock::Timestamps
        })
    }

    /// Every override parses as `--set` takes it.
    pub fn overrides(&mut self, set: &[String]) {
        for (i, text) in set.iter().enumerate() {
            if let Err(e) = ParamSet::default().parse_set(text) {
                let seg = [PathSeg::field("set"), PathSeg::Index(i)];
                self.at(&seg, &e.message);
            }
        }
    }

    /// Scene paths by name.
    pub fn paths(&mut self, path: &[PathSeg], names: &[String]) -> Vec<ScenePath> {
        self.not_empty(path, names.len());
        self.unique(path, names);
        let mut paths = Vec::new();
        for (i, name) in names.iter().enumerate() {
            match name.as_str() {
                "raster" => paths.push(ScenePath::Raster),
                "raycast" => paths.push(ScenePath::Raycast),
                _ => {
                    let seg = [path, &[PathSeg::Index(i)]].concat();
                    self.at(&seg, &format!("`{name}`: expected raster or raycast"));
                }
            }
        }
        paths
    }

    /// Variants by name.
    pub fn variants(&mut self, path: &[PathSeg], names: &[String]) -> Vec<&'static Variant> {
        self.not_empty(path, names.len());
        self.unique(path, names);
        let mut variants = Vec::new();
        for (i, name) in names.iter().enumerate() {
            match Variant::by_name(name) {
                Ok(v) => variants.push(v),
                Err(e) => self.at(&[path, &[PathSeg::Index(i)]].concat(), &e.to_string()),
            }
        }
        variants
    }

    /// Profile names that `known` holds.
    pub fn profiles(&mut self, path: &[PathSeg], names: &[String], known: &[String]) {
        self.not_empty(path, names.len());
        self.unique(path, names);
        for (i, name) in names.iter().enumerate() {
            self.profile(&[path, &[PathSeg::Index(i)]].concat(), name, known);
        }
    }

    fn profile(&mut self, path: &[PathSeg], name: &str, known: &[String]) {
        if !known.iter().any(|k| k == name) {
            let list = known.join(", ");
            self.at(
                path,
                &format!("no profile `{name}`; expected one of: {list}"),
            );
        }
    }

    /// The budgets, each with a known profile, a size and a positive finite figure.
    pub fn budgets(&mut self, budgets: &[BudgetFile], known: &[String]) -> Vec<Budget> {
        let mut out = Vec::new();
        for (i, b) in budgets.iter().enumerate() {
            let at = |field: &str| entry("memory_budgets", i, field);
            self.profile(&at("profile"), &b.profile, known);
            let size = self.size(&at("size"), &b.size);
            if !(b.mib.is_finite() && b.mib > 0.0) {
                self.at(&at("mib"), "expected a positive number of MiB");
            }
            out.extend(size.map(|size| Budget {
                profile: b.profile.clone(),
                size,
                mib: b.mib,
                note: b.note.clone(),
            }));
        }
        out
    }

    /// The skip patterns, each naming a scene the suite runs, a known profile, one of its
    /// sizes, a scene path.
    pub fn skips(
        &mut self,
        skips: &[SkipFile],
        known: &[String],
        scenes: &[&str],
        sizes: &[String],
    ) -> Vec<Skip> {
        let mut out = Vec::new();
        for (i, s) in skips.iter().enumerate() {
            let at = |field: &str| entry("skip", i, field);
            if let Some(scene) = s.scene.as_deref().filter(|n| !scenes.contains(n)) {
                self.at(
                    &at("scene"),
                    &format!("`{scene}` is not one of the suite's scenes"),
                );
            }
            if let Some(profile) = &s.profile {
                self.profile(&at("profile"), profile, known);
            }
            let size = s.size.as_ref().and_then(|text| match sizes.contains(text) {
                true => self.size(&at("size"), text),
                false => {
                    self.at(&at("size"), &format!("`{text}` is not one of `sizes`"));
                    None
                }
            });
            let path = s.scene_path.as_ref().and_then(|p| {
                self.paths(&at("scene_path"), std::slice::from_ref(p))
                    .first()
                    .copied()
            });
            out.push(Skip {
                scene: s.scene.clone(),
                profile: s.profile.clone(),
                size,
                path,
            });
        }
        out
    }

    /// The stability cases: every case named must exist, and by default those of `scenes`.
    pub fn stability(
        &mut self,
        s: &StabilityFile,
        known: &[String],
        scenes: &[&str],
    ) -> Option<StabilitySpec> {
        let at = |field: &str| vec![PathSeg::field("stability"), PathSeg::field(field)];
        let size = self.size(&at("size"), &s.size);
        self.at_least(&at("positions"), s.positions, 1);
        self.profile(&at("profile"), &s.profile, known);
        let variants = self.variants(&at("variants"), &s.variants);
        let mut cases = Vec::new();
        for (i, name) in s.cases.iter().enumerate() {
            match CASES.iter().find(|c| c.name == name) {
                Some(case) => cases.push(case),
                None => {
                    let list: Vec<&str> = CASES.iter().map(|c| c.name).collect();
                    let seg = [at("cases"), vec![PathSeg::Index(i)]].concat();
                    let message = format!("no case `{name}`; expected one of: {}", list.join(", "));
                    self.at(&seg, &message);
                }
            }
        }
        if s.cases.is_empty() {
            cases = cases_of(scenes);
            if cases.is_empty() {
                let message = "no stability case uses the suite's scenes: name its `cases`";
                self.at(&[PathSeg::field("stability")], message);
            }
        }
        Some(StabilitySpec {
            size: size?,
            positions: s.positions,
            profile: s.profile.clone(),
            variants,
            cases,
        })
    }
}

/// The cases whose scene the suite runs, in report order.
pub fn cases_of(scenes: &[&str]) -> Vec<&'static Case> {
    CASES.iter().filter(|c| scenes.contains(&c.scene)).collect()
}
