//! Suite files of `epigraph bench --suite`: which scenes, variants, profiles, sizes and scene
//! paths run, under which frames, clock, ground truth and overrides, with optional per-size
//! selections, memory budgets and stability cases. Every problem is reported at its
//! `file:line:column`; a checked suite expands into its runs.

use super::bench_lights::{check_light_counts, expand_suite_scenes};
use super::bench_measure::Clock;
use super::bench_select::{profile_names, ron_names};
use super::bench_suite_file::{AtSize, Checker, SuiteFile};
use super::bench_suite_runs::Skip;
use super::frame_setup::load_scene;
use epigraph_frame::scene_meshes::has_meshes;
use epigraph_frame::stability::Case;
use epigraph_frame::Variant;
use epigraph_graph::source::{file_exists, load_ron, PathSeg};
use epigraph_scene::Scene;
use std::path::{Path, PathBuf};

/// Where `--suite NAME` is looked up, as `SUITE_DIR/NAME.ron`.
pub const SUITE_DIR: &str = "graphs/suites";

/// How the scene passes draw the scene: the host graph's `raster` parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ScenePath {
    /// `raster: 1`: the primitives tessellated and drawn as meshes (an engine's case).
    Raster,
    /// `raster: 0`: the primitives ray-cast (the reference's case).
    Raycast,
}

impl ScenePath {
    /// The name suite files, rows and the report use.
    pub fn name(self) -> &'static str {
        match self {
            ScenePath::Raster => "raster",
            ScenePath::Raycast => "raycast",
        }
    }

    /// The `--set` that selects it.
    pub fn set(self) -> &'static str {
        match self {
            ScenePath::Raster => "raster=1",
            ScenePath::Raycast => "raster=0",
        }
    }
}

/// The runs at one size and what they run under.
#[derive(Debug, Clone)]
pub struct SizeGroup {
    /// Width and height.
    pub size: [u32; 2],
    /// Indices into [`Suite::scenes`].
    pub scenes: Vec<usize>,
    /// Variants; the brute-force references they need run too.
    pub variants: Vec<&'static Variant>,
    /// Profile names.
    pub profiles: Vec<String>,
    /// Scene paths every run takes.
    pub paths: Vec<ScenePath>,
    /// Timed frames per run.
    pub frames: usize,
    /// Untimed frames first.
    pub warmup: usize,
    /// Shadow-map size of the ground truth.
    pub truth_shadow: u32,
    /// March steps per shadow-map texel of the ground truth.
    pub truth_substeps: u32,
}

/// A memory budget: the technique memory (the slides' rule) of `profile` at `size` and at
/// every size no wider and no taller.
#[derive(Debug, Clone)]
pub struct Budget {
    /// Profile name.
    pub profile: String,
    /// The largest screen it applies at.
    pub size: [u32; 2],
    /// The budget in MiB.
    pub mib: f64,
    /// Where the figure comes from.
    pub note: String,
}

/// The stability cases a suite runs, at a small size.
#[derive(Debug, Clone)]
pub struct StabilitySpec {
    /// Width and height.
    pub size: [u32; 2],
    /// Sweep positions per case.
    pub positions: usize,
    /// Profile whose parameters and bounds apply.
    pub profile: String,
    /// Variants held against brute force.
    pub variants: Vec<&'static Variant>,
    /// The cases.
    pub cases: Vec<&'static Case>,
}

/// A checked suite.
pub struct Suite {
    /// The file's stem.
    pub name: String,
    /// The file read.
    pub file: PathBuf,
    /// Every scene any size runs, loaded.
    pub scenes: Vec<(String, Scene)>,
    /// One group per size, in the file's order.
    pub groups: Vec<SizeGroup>,
    /// Where stage and pass times come from.
    pub clock: Clock,
    /// Overrides for every run (`name=value`).
    pub set: Vec<String>,
    /// Memory budgets.
    pub budgets: Vec<Budget>,
    /// The stability cases, if any.
    pub stability: Option<StabilitySpec>,
    /// Runs left out.
    pub skip: Vec<Skip>,
    /// The light counts each scene runs at (empty: with all its lights); [`Suite::scenes`]
    /// holds each scene once per count.
    pub light_counts: Vec<usize>,
}

/// The file `--suite` names: `graphs/suites/NAME.ron` for a bare name, else the path; an
/// unknown name lists the shipped suites.
pub fn suite_path(name: &str) -> Result<PathBuf, String> {
    if name.ends_with(".ron") || name.contains('/') {
        return Ok(PathBuf::from(name));
    }
    let path = Path::new(SUITE_DIR).join(format!("{name}.ron"));
    if !file_exists(&path) {
        let known = ron_names(Path::new(SUITE_DIR))
            .unwrap_or_default()
            .join(", ");
        return Err(format!(
            "--suite {name}: no suite {}; expected one of: {known}, or a path to a .ron file",
            path.display()
        ));
    }
    Ok(path)
}

/// Reads and checks the suite `name`; scene names are looked up in `scene_dir`, profiles in
/// `profiles_file`.
pub fn load_suite(name: &str, scene_dir: &Path, profiles_file: &Path) -> Result<Suite, String> {
    let file = suite_path(name)?;
    let (raw, map) = load_ron::<SuiteFile>(&file).map_err(|e| e.to_string())?;
    let mut check = Checker::new(&file, &map);
    if raw.version != 1 {
        check.at(&[PathSeg::field("version")], "expected version 1");
    }
    let profiles = profile_names(profiles_file)?;
    let mut scenes: Vec<(String, Scene)> = Vec::new();
    let mut groups = Vec::new();
    for (i, text) in raw.sizes.iter().enumerate() {
        let Some(size) = check.size(&[PathSeg::field("sizes"), PathSeg::Index(i)], text) else {
            continue;
        };
        let at = raw.per_size.get(text);
        let group = size_group(
            &raw,
            at,
            text,
            size,
            &profiles,
            scene_dir,
            &mut scenes,
            &mut check,
        );
        groups.push(group);
    }
    check.not_empty(&[PathSeg::field("sizes")], raw.sizes.len());
    check.unique(&[PathSeg::field("sizes")], &raw.sizes);
    for key in raw.per_size.keys() {
        if !raw.sizes.contains(key) {
            let seg = [PathSeg::field("per_size"), PathSeg::key(key)];
            check.at(&seg, &format!("`{key}` is not one of `sizes`"));
        }
    }
    let clock = check.clock(&raw.clock);
    check.overrides(&raw.set);
    let budgets = check.budgets(&raw.memory_budgets, &profiles);
    let names: Vec<&str> = scenes.iter().map(|(n, _)| n.as_str()).collect();
    let stability = raw
        .stability
        .as_ref()
        .and_then(|s| check.stability(s, &profiles, &names));
    let skip = check.skips(&raw.skip, &profiles, &names, &raw.sizes);
    check_light_counts(&mut check, &raw.light_counts, &scenes);
    check.finish()?;
    expand_suite_scenes(&mut scenes, &mut groups, &raw.light_counts);
    Ok(Suite {
        name: file
            .file_stem()
            .map_or_else(|| name.to_owned(), |s| s.to_string_lossy().into_owned()),
        file,
        scenes,
        groups,
        clock,
        set: raw.set.clone(),
        budgets,
        stability,
        skip,
        light_counts: raw.light_counts.clone(),
    })
}

/// The selection at one size: the file's lists, or the size's own where `per_size` gives
/// them; scenes are loaded into `scenes` once.
#[allow(clippy::too_many_arguments)]
fn size_group(
    raw: &SuiteFile,
    at: Option<&AtSize>,
    key: &str,
    size: [u32; 2],
    profiles: &[String],
    scene_dir: &Path,
    scenes: &mut Vec<(String, Scene)>,
    check: &mut Checker,
) -> SizeGroup {
    // Where a list is written: the size's own entry, or the file's.
    let field = |name: &str, own: bool| -> Vec<PathSeg> {
        match own {
            true => vec![
                PathSeg::field("per_size"),
                PathSeg::key(key),
                PathSeg::field(name),
            ],
            false => vec![PathSeg::field(name)],
        }
    };
    let pick = |own: Option<&Vec<String>>, all: &Vec<String>| own.unwrap_or(all).clone();
    let own_scenes = at.and_then(|a| a.scenes.as_ref());
    let own_variants = at.and_then(|a| a.variants.as_ref());
    let own_profiles = at.and_then(|a| a.profiles.as_ref());
    let own_paths = at.and_then(|a| a.scene_paths.as_ref());
    let scene_field = field("scenes", own_scenes.is_some());
    let scene_names = pick(own_scenes, &raw.scenes);
    let paths = check.paths(
        &field("scene_paths", own_paths.is_some()),
        &pick(own_paths, &raw.scene_paths),
    );
    let mut indices = Vec::new();
    for (i, name) in scene_names.iter().enumerate() {
        let seg = [scene_field.clone(), vec![PathSeg::Index(i)]].concat();
        let index = match scenes.iter().position(|(n, _)| n == name) {
            Some(k) => k,
            None => match find_scene(scene_dir, name) {
                Ok(path) => match load_scene(&path) {
                    Ok(scene) => {
                        scenes.push((name.clone(), scene));
                        scenes.len() - 1
                    }
                    Err(e) => {
                        check.push(e);
                        continue;
                    }
                },
                Err(e) => {
                    check.at(&seg, &e);
                    continue;
                }
            },
        };
        if has_meshes(&scenes[index].1) && paths.contains(&ScenePath::Raycast) {
            check.at(
                &seg,
                &format!(
                    "scene `{name}` brings meshes, which only the `raster` scene path draws; \
                     run it at a size whose `scene_paths` is [\"raster\"]"
                ),
            );
        }
        indices.push(index);
    }
    check.not_empty(&scene_field, scene_names.len());
    check.unique(&scene_field, &scene_names);
    let variants = check.variants(
        &field("variants", own_variants.is_some()),
        &pick(own_variants, &raw.variants),
    );
    let profile_field = field("profiles", own_profiles.is_some());
    let chosen = pick(own_profiles, &raw.profiles);
    check.profiles(&profile_field, &chosen, profiles);
    let truth_shadow = at.and_then(|a| a.truth_shadow).unwrap_or(raw.truth_shadow);
    let truth_substeps = at
        .and_then(|a| a.truth_substeps)
        .unwrap_or(raw.truth_substeps);
    let frames = at.and_then(|a| a.frames).unwrap_or(raw.frames);
    let own = |f: fn(&AtSize) -> bool| at.is_some_and(f);
    check.at_least(&field("frames", own(|a| a.frames.is_some())), frames, 1);
    check.at_least(
        &field("truth_shadow", own(|a| a.truth_shadow.is_some())),
        truth_shadow as usize,
        1,
    );
    if !(1..=2).contains(&truth_substeps) {
        let seg = field("truth_substeps", own(|a| a.truth_substeps.is_some()));
        check.at(&seg, "expected 1 or 2 march steps per shadow-map texel");
    }
    SizeGroup {
        size,
        scenes: indices,
        variants,
        profiles: chosen,
        paths,
        frames,
        warmup: at.and_then(|a| a.warmup).unwrap_or(raw.warmup),
        truth_shadow,
        truth_substeps,
    }
}

/// The file of scene `name` in `dir`, or an error naming it with the known scenes.
fn find_scene(dir: &Path, name: &str) -> Result<PathBuf, String> {
    let path = dir.join(format!("{name}.ron"));
    if file_exists(&path) {
        return Ok(path);
    }
    let known = ron_names(dir).unwrap_or_default().join(", ");
    Err(format!(
        "no scene `{name}` in {}; expected one of: {known}",
        dir.display()
    ))
}
