//! The page's query string (`?scene=stained_glass&profile=lavapipe&size=160x90`) as frame
//! settings. Pure, so that its rules are tested natively.

use epigraph_frame::settings::{Settings, MODEST_SIZE};
use epigraph_frame::{Variant, DEFAULT_GRAPH};
use epigraph_graph::ParamSet;
use std::path::PathBuf;

/// Where scene names without a path are looked up.
pub const SCENE_DIR: &str = "graphs/scenes";

/// The scene a page without `scene=` shows, as `render` does.
pub const DEFAULT_SCENE: &str = "graphs/scenes/spot_colonnade.ron";

/// The profile file the page reads.
pub const PROFILES: &str = "graphs/profiles.ron";

/// The keys the page understands, for the error that names an unknown one.
const KEYS: &str = "scene, graph, variant, profile, size, set";

/// Settings from the query's key and value pairs (already percent-decoded, in order):
/// `scene` (a name in `graphs/scenes` or a bundled path), `graph`, `variant`, `profile`,
/// `size=WxH` and `set=name=value` (repeatable). An unknown key or a malformed value is an
/// error naming it.
pub fn settings(pairs: &[(String, String)]) -> Result<Settings, String> {
    let mut settings = Settings {
        scene: PathBuf::from(DEFAULT_SCENE),
        graph: PathBuf::from(DEFAULT_GRAPH),
        shaders: PathBuf::from("shaders"),
        profiles: PathBuf::from(PROFILES),
        profile: None,
        variant: Variant::by_name("epipolar").map_err(|e| e.to_string())?,
        screen: MODEST_SIZE,
        overrides: ParamSet::default(),
    };
    let mut size = None;
    for (key, value) in pairs {
        match key.as_str() {
            "scene" => settings.scene = scene_path(value),
            "graph" => settings.graph = PathBuf::from(value),
            "variant" => {
                settings.variant = Variant::by_name(value).map_err(|e| format!("variant: {e}"))?
            }
            "profile" => settings.profile = Some(value.clone()).filter(|p| !p.is_empty()),
            "size" => size = Some(parse_size(value)?),
            "set" => {
                let (name, number) = parse_set(value)?;
                settings.overrides = settings.overrides.with(&name, number);
            }
            _ => return Err(format!("unknown page option `{key}` (known: {KEYS})")),
        }
    }
    settings.sized(size)
}

/// A scene name (`stained_glass`) as its file in [`SCENE_DIR`]; a path is kept.
pub fn scene_path(value: &str) -> PathBuf {
    if value.contains('/') || value.ends_with(".ron") {
        PathBuf::from(value)
    } else {
        PathBuf::from(format!("{SCENE_DIR}/{value}.ron"))
    }
}

/// `WxH`, both at least 1.
fn parse_size(value: &str) -> Result<[u32; 2], String> {
    let bad = || format!("size: expected WIDTHxHEIGHT such as 160x90, got `{value}`");
    let (w, h) = value.split_once('x').ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    if w == 0 || h == 0 {
        return Err(bad());
    }
    Ok([w, h])
}

/// `name=value` with a finite number.
fn parse_set(value: &str) -> Result<(String, f64), String> {
    let bad = || format!("set: expected name=number such as slices=64, got `{value}`");
    let (name, number) = value.split_once('=').ok_or_else(bad)?;
    let number: f64 = number.trim().parse().map_err(|_| bad())?;
    if name.trim().is_empty() || !number.is_finite() {
        return Err(bad());
    }
    Ok((name.trim().to_owned(), number))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pairs(list: &[(&str, &str)]) -> Vec<(String, String)> {
        list.iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect()
    }

    #[test]
    fn defaults_are_renders() {
        let s = settings(&[]).unwrap();
        assert_eq!(s.scene, PathBuf::from(DEFAULT_SCENE));
        assert_eq!(s.graph, PathBuf::from(DEFAULT_GRAPH));
        assert_eq!(s.variant.name, "epipolar");
        assert_eq!(s.screen, MODEST_SIZE);
    }

    #[test]
    fn options_reach_the_settings() {
        let s = settings(&pairs(&[
            ("scene", "stained_glass"),
            ("variant", "brute_force"),
            ("size", "160x90"),
            ("set", "slices=64"),
        ]))
        .unwrap();
        assert_eq!(s.scene, PathBuf::from("graphs/scenes/stained_glass.ron"));
        assert_eq!(s.variant.name, "brute_force");
        assert_eq!(s.screen, [160, 90]);
        assert_eq!(s.overrides.get("slices"), Some(64.0));
    }

    #[test]
    fn bad_options_are_named() {
        let err = settings(&pairs(&[("sise", "1x1")])).unwrap_err();
        assert!(err.contains("unknown page option `sise`"), "{err}");
        let err = settings(&pairs(&[("size", "160by90")])).unwrap_err();
        assert!(err.contains("got `160by90`"), "{err}");
        let err = settings(&pairs(&[("size", "0x90")])).unwrap_err();
        assert!(err.contains("size:"), "{err}");
        let err = settings(&pairs(&[("set", "slices")])).unwrap_err();
        assert!(err.contains("name=number"), "{err}");
        let err = settings(&pairs(&[("variant", "nope")])).unwrap_err();
        assert!(err.starts_with("variant:"), "{err}");
    }

    #[test]
    fn scene_paths_are_kept() {
        assert_eq!(
            scene_path("graphs/scenes/atrium.ron"),
            PathBuf::from("graphs/scenes/atrium.ron")
        );
        assert_eq!(
            scene_path("atrium"),
            PathBuf::from("graphs/scenes/atrium.ron")
        );
    }
}
