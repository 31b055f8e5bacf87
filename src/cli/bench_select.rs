//! What `epigraph bench` runs: the scenes, profiles (with a `--sweep`) and variants selected
//! on the command line or by a suite file, and the scene x profile x variant runs they make,
//! references first.

use super::bench::{profiles_params, BenchArgs};
use super::frame_setup::load_scene;
use epigraph_frame::variant::Method;
use epigraph_frame::{Variant, VARIANTS};
use epigraph_graph::source::load_ron;
use epigraph_scene::Scene;
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

/// One scene x profile x variant to run.
pub struct Run {
    /// Index into the scenes given to [`plan_runs`].
    pub scene: usize,
    /// Profile label (`profile` or `profile NAME=V` under a sweep).
    pub profile: String,
    /// The variant.
    pub variant: &'static Variant,
    /// Whether it becomes a row (references needed by a requested variant run anyway).
    pub reported: bool,
}

/// Every profile once per value of `sweep` (`NAME=V1,V2,...`), labelled `profile NAME=V`.
pub fn with_sweep(profiles: Vec<String>, sweep: Option<&str>) -> Result<Vec<String>, String> {
    let Some(sweep) = sweep else {
        return Ok(profiles);
    };
    let bad = || format!("--sweep `{sweep}`: expected NAME=V1,V2,... with numbers");
    let (name, values) = sweep.split_once('=').ok_or_else(bad)?;
    let values: Vec<&str> = values.split(',').map(str::trim).collect();
    if name.trim().is_empty() || values.iter().any(|v| v.parse::<f64>().is_err()) {
        return Err(bad());
    }
    Ok(profiles
        .iter()
        .flat_map(|p| {
            values
                .iter()
                .map(move |v| format!("{p} {}={v}", name.trim()))
        })
        .collect())
}

/// Every scene x profile x variant, references first where a requested variant needs one;
/// a profile that sets only one method's parameters (`froxel_16x64`, `march_64`) runs only
/// that method's variants, since it would leave every other variant at its defaults.
pub fn plan_runs(
    scenes: &[&Scene],
    profiles: &[String],
    requested: &[&'static Variant],
    namespaces: &HashMap<String, Method>,
) -> Vec<Run> {
    let mut runs = Vec::new();
    for (s, scene) in scenes.iter().enumerate() {
        let applies = |v: &Variant| !v.uncolored || scene.glass.is_some();
        for profile in profiles {
            let base = profile.split_once(' ').map_or(profile.as_str(), |(p, _)| p);
            let method = namespaces.get(base).copied();
            let wanted: Vec<&Variant> = requested
                .iter()
                .copied()
                .filter(|v| applies(v) && method.is_none_or(|m| same_graph(m, v.method)))
                .collect();
            for variant in VARIANTS {
                let reported = wanted.contains(&variant);
                let needed = wanted.iter().any(|w| w.reference() == variant);
                if reported || needed {
                    runs.push(Run {
                        scene: s,
                        profile: profile.clone(),
                        variant,
                        reported,
                    });
                }
            }
        }
    }
    runs
}

/// The `--scenes` (default every scene of `--scene-dir`), each loaded.
pub fn select_scenes(args: &BenchArgs) -> Result<Vec<(String, Scene)>, String> {
    let mut names = args.scenes.clone();
    if names.is_empty() {
        names = ron_names(&args.scene_dir)?;
    }
    names
        .iter()
        .map(|name| {
            let path = args.scene_dir.join(format!("{name}.ron"));
            if !epigraph_source::file_exists(&path) {
                let known = ron_names(&args.scene_dir).unwrap_or_default().join(", ");
                return Err(format!(
                    "--scenes: no scene `{name}` in {}; expected one of: {known}",
                    args.scene_dir.display()
                ));
            }
            Ok((name.clone(), load_scene(&path)?))
        })
        .collect()
}

/// The stems of the `.ron` files in `dir`, sorted (scenes, suites); the shipped files answer
/// where the folder is not on disk, as every file read does.
pub fn ron_names(dir: &Path) -> Result<Vec<String>, String> {
    let paths: Vec<PathBuf> = match std::fs::read_dir(dir) {
        Ok(entries) => entries.filter_map(|e| e.ok()).map(|e| e.path()).collect(),
        Err(_) if dir.is_relative() && !dir.exists() => epigraph_source::bundled_paths()
            .into_iter()
            .map(PathBuf::from)
            .filter(|p| p.parent() == Some(dir))
            .collect(),
        Err(e) => return Err(format!("{}: {e}", dir.display())),
    };
    let mut names: Vec<String> = paths
        .into_iter()
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .collect();
    names.sort();
    Ok(names)
}

/// The `--profiles` (default every profile of the file), each checked.
pub fn select_profiles(args: &BenchArgs) -> Result<Vec<String>, String> {
    if !args.profiles.is_empty() {
        for p in &args.profiles {
            profiles_params(args, p)?;
        }
        return Ok(args.profiles.clone());
    }
    profile_names(&args.profiles_file)
}

/// The profile file's shape, for its names.
#[derive(serde::Deserialize)]
struct ProfileFile {
    #[allow(dead_code)]
    version: u32,
    profiles: BTreeMap<String, BTreeMap<String, f64>>,
}

/// The profiles whose every parameter belongs to one method's graph (`froxel.*` to the
/// froxel grid, `march.*` to the march), by name.
pub fn profile_namespaces(path: &Path) -> Result<HashMap<String, Method>, String> {
    let (file, _) = load_ron::<ProfileFile>(path).map_err(|e| e.to_string())?;
    let of = |key: &str| match key.split_once('.') {
        Some(("froxel", _)) => Some(Method::Froxel),
        Some(("march", _)) => Some(Method::March),
        _ => None,
    };
    Ok(file
        .profiles
        .into_iter()
        .filter_map(|(name, values)| {
            let mut methods = values.keys().map(|k| of(k));
            let first = methods.next()??;
            methods.all(|m| m == Some(first)).then_some((name, first))
        })
        .collect())
}

/// Whether two methods run the same graph (the march at full and at half resolution do).
fn same_graph(a: Method, b: Method) -> bool {
    let graph = |m| match m {
        Method::MarchHalf => Method::March,
        other => other,
    };
    graph(a) == graph(b)
}

/// The profile names of a profile file, sorted; syntax errors are positioned.
pub fn profile_names(path: &Path) -> Result<Vec<String>, String> {
    let (file, _) = load_ron::<ProfileFile>(path).map_err(|e| e.to_string())?;
    Ok(file.profiles.into_keys().collect())
}

/// The `--variants` (default all).
pub fn select_variants(args: &BenchArgs) -> Result<Vec<&'static Variant>, String> {
    if args.variants.is_empty() {
        return Ok(VARIANTS.iter().collect());
    }
    args.variants
        .iter()
        .map(|v| Variant::by_name(v).map_err(|e| format!("--variants: {e}")))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::with_sweep;

    #[test]
    fn a_sweep_labels_every_profile_once_per_value() {
        let profiles = vec!["low".to_owned(), "balanced".to_owned()];
        assert_eq!(
            with_sweep(profiles.clone(), Some("minmax_build=0, 2")).unwrap(),
            [
                "low minmax_build=0",
                "low minmax_build=2",
                "balanced minmax_build=0",
                "balanced minmax_build=2"
            ]
        );
        assert_eq!(with_sweep(profiles.clone(), None).unwrap(), profiles);
        for bad in ["minmax_build", "=1", "minmax_build=1,x"] {
            assert_eq!(
                with_sweep(profiles.clone(), Some(bad)).unwrap_err(),
                format!("--sweep `{bad}`: expected NAME=V1,V2,... with numbers")
            );
        }
    }
}
