//! What an interactive host's parameter controls show, grouped: the window viewer's overlay
//! and the web page both draw this [`Panel`].
//!
//! A graph parameter is one of three things to a host:
//! - set by the host itself ([`HOST_SET`]: the screen, the scene's buffer sizes): not shown;
//! - decided by the scene ([`SCENE_DECIDED`]: its light kind, glass, shadow casters, tracing
//!   distance, meshes) or by the variant (its switches, [`Variant::overrides`]): a [`Fact`],
//!   shown as a read-only line (`point light: yes`), since an override of it is refused;
//! - anything else: a [`Control`] within its declared range, in the [`Group`] of the stage it
//!   tunes (epipolar sampling, min/max trees, shadow map, froxel grid, ...).

use crate::scene_inputs::SCENE_DECIDED;
use crate::settings::HOST_SET;
use crate::variant::Variant;
use epigraph_graph::GraphDesc;
use serde::Serialize;
use std::collections::BTreeMap;

/// Who decides a parameter no control moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DecidedBy {
    /// The scene file (light, glass, casters, distance, meshes).
    Scene,
    /// The variant picked (method and its switches).
    Variant,
}

/// A value the scene or the variant decides, shown read-only.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fact {
    /// The parameter.
    pub name: String,
    /// What the line says it is: `point light`.
    pub label: String,
    /// The value the plan runs.
    pub value: f64,
    /// The value as the line shows it: `yes` / `no` for a switch, else the number.
    pub text: String,
    /// Who decides it.
    pub by: DecidedBy,
}

/// A parameter a control moves, within its declared range.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Control {
    /// The parameter.
    pub name: String,
    /// The value the plan runs.
    pub value: f64,
    /// Smallest allowed value, if declared.
    pub min: Option<f64>,
    /// Largest allowed value, if declared.
    pub max: Option<f64>,
    /// Whole numbers only.
    pub integer: bool,
}

/// The controls of one stage.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Group {
    /// What it tunes: `epipolar sampling`.
    pub title: String,
    /// Its controls, in the group's order.
    pub controls: Vec<Control>,
}

/// Everything the parameter part of a host's overlay shows.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Panel {
    /// What the scene decides, then what the variant decides.
    pub facts: Vec<Fact>,
    /// The controls, group by group.
    pub groups: Vec<Group>,
}

/// The groups in the order shown, each with the parameters it holds: a name, or a prefix
/// where it ends in `.` or `_`. A parameter none names lands in a group named after the
/// graph file that declares it (a custom graph's parameters under its own name).
const GROUPS: &[(&str, &[&str])] = &[
    (
        "epipolar sampling",
        &[
            "slices",
            "samples",
            "initial_step",
            "epipole_density",
            "refine_threshold",
            "refine_criterion",
            "inscatter_threshold",
            "fixup_steps",
            "work_list",
        ],
    ),
    (
        "min/max trees",
        &["use_trees", "minmax_res", "max_step", "minmax_build"],
    ),
    ("shadow map", &["shadow."]),
    ("cascaded shadow map", &["cascades", "cascade."]),
    ("point-light table", &["table."]),
    ("froxel grid", &["froxel."]),
    ("march", &["march.", "march_"]),
    ("brute force", &["brute."]),
    ("scene passes", &["raster", "light_color."]),
    ("atmosphere", &["atmosphere.", "shafts", "outdoor."]),
    ("method", &["brute_force", "method", "temporal"]),
];

/// Who decides `name` under `variant`, if not the user: the variant's switches win over
/// the scene (an `_uncolored` variant turns the scene's coloured shafts off).
pub fn decided_by(name: &str, variant: &Variant) -> Option<DecidedBy> {
    if variant.overrides().get(name).is_some() {
        Some(DecidedBy::Variant)
    } else if SCENE_DECIDED.contains(&name) {
        Some(DecidedBy::Scene)
    } else {
        None
    }
}

/// The group `name` lands in, and its place among the group's names.
fn placed(name: &str) -> Option<(usize, usize)> {
    GROUPS.iter().enumerate().find_map(|(g, (_, names))| {
        names
            .iter()
            .position(|n| {
                let prefix = n.ends_with('.') || n.ends_with('_');
                if prefix {
                    name.starts_with(n)
                } else {
                    name == *n
                }
            })
            .map(|i| (g, i))
    })
}

/// The title of the group a control of `name` lands in (see [`GROUPS`]).
pub fn group_of(name: &str, desc: &GraphDesc) -> String {
    match placed(name) {
        Some((g, _)) => GROUPS[g].0.to_owned(),
        None => declaring_file(name, desc),
    }
}

/// The stem of the file whose default of `name` wins (`bloom` for `bloom.ron`).
fn declaring_file(name: &str, desc: &GraphDesc) -> String {
    desc.params
        .get(name)
        .and_then(|p| p.value.location.file.file_stem())
        .map_or_else(|| "other".to_owned(), |s| s.to_string_lossy().into_owned())
}

/// The panel for `desc` running with the plan's parameter `values` under `variant`: every
/// parameter the graph declares and the plan resolved, but those the host sets.
pub fn panel(desc: &GraphDesc, values: &BTreeMap<String, f64>, variant: &Variant) -> Panel {
    let mut facts = Vec::new();
    let mut placed_controls: Vec<((usize, usize), String, Control)> = Vec::new();
    let mut extra_groups: Vec<String> = Vec::new();
    for name in desc.params.keys() {
        // A repeated copy's own parameters (`light_2_scatter/point_light`) follow the
        // scene's light masks, which the panel shows as facts.
        if HOST_SET.contains(&name.as_str()) || name.contains('/') {
            continue;
        }
        let Some(&value) = values.get(name) else {
            continue;
        };
        let range = desc.ranges.get(name).map(|r| r.value).unwrap_or_default();
        if let Some(by) = decided_by(name, variant) {
            let switch = range.integer && range.min == Some(0.0) && range.max == Some(1.0);
            let text = match (switch, value != 0.0) {
                (true, true) => "yes".to_owned(),
                (true, false) => "no".to_owned(),
                (false, _) => format!("{value}"),
            };
            facts.push(Fact {
                name: name.clone(),
                label: name.replace(['_', '.'], " "),
                value,
                text,
                by,
            });
            continue;
        }
        let control = Control {
            name: name.clone(),
            value,
            min: range.min,
            max: range.max,
            integer: range.integer,
        };
        let (key, title) = match placed(name) {
            Some(key) => (key, GROUPS[key.0].0.to_owned()),
            None => {
                let title = declaring_file(name, desc);
                let index = match extra_groups.iter().position(|t| *t == title) {
                    Some(i) => i,
                    None => {
                        extra_groups.push(title.clone());
                        extra_groups.len() - 1
                    }
                };
                ((GROUPS.len() + index, 0), title)
            }
        };
        placed_controls.push((key, title, control));
    }
    // Scene facts before the variant's, each in SCENE_DECIDED's or name order.
    let scene_order = |f: &Fact| SCENE_DECIDED.iter().position(|n| *n == f.name);
    facts.sort_by_key(|f| (f.by == DecidedBy::Variant, scene_order(f)));
    placed_controls.sort_by(|a, b| a.0.cmp(&b.0).then_with(|| a.2.name.cmp(&b.2.name)));
    let mut groups: Vec<Group> = Vec::new();
    for (_, title, control) in placed_controls {
        match groups.last_mut() {
            Some(g) if g.title == title => g.controls.push(control),
            _ => groups.push(Group {
                title,
                controls: vec![control],
            }),
        }
    }
    Panel { facts, groups }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::driver::FrameSpec;
    use std::path::{Path, PathBuf};

    fn repo() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
    }

    /// The panel of `graphs/frame.ron` for a shipped scene and a variant, as a host builds it
    /// from the compiled plan (no device needed).
    fn frame_panel(scene: &str, variant: &str) -> (GraphDesc, Panel) {
        let root = repo();
        let scene = epigraph_scene::load(&root.join(format!("graphs/scenes/{scene}.ron")))
            .unwrap_or_else(|e| panic!("{e}"));
        let variant = Variant::by_name(variant).unwrap_or_else(|e| panic!("{e}"));
        let spec = FrameSpec::new(&root, variant);
        let plan = spec.compile(&scene).unwrap_or_else(|e| panic!("{e}"));
        let desc = epigraph_graph::load(&spec.graph).unwrap_or_else(|e| panic!("{e}"));
        let panel = panel(&desc, &plan.params, variant);
        (desc, panel)
    }

    fn fact<'a>(panel: &'a Panel, name: &str) -> Option<&'a Fact> {
        panel.facts.iter().find(|f| f.name == name)
    }

    fn group_with<'a>(panel: &'a Panel, name: &str) -> Option<&'a str> {
        panel
            .groups
            .iter()
            .find(|g| g.controls.iter().any(|c| c.name == name))
            .map(|g| g.title.as_str())
    }

    #[test]
    fn the_scene_decides_its_light_glass_casters_distance_and_meshes() {
        let (_, panel) = frame_panel("spot_colonnade", "epipolar");
        for name in SCENE_DECIDED {
            let f = fact(&panel, name).unwrap_or_else(|| panic!("{name} is no fact"));
            assert_eq!(f.by, DecidedBy::Scene, "{name}");
            assert_eq!(group_with(&panel, name), None, "{name} has a control too");
        }
        let line = |name: &str| {
            let f = fact(&panel, name).expect("a fact");
            format!("{}: {}", f.label, f.text)
        };
        assert_eq!(line("point_light"), "point light: yes");
        assert_eq!(line("spot_light"), "spot light: yes");
        assert_eq!(line("directional_light"), "directional light: no");
        assert_eq!(line("colored_shafts"), "colored shafts: no");
        assert_eq!(line("scene_meshes"), "scene meshes: no");
        assert!(line("max_distance").starts_with("max distance: "));
        // The scene's facts come first, in the list's order.
        let first: Vec<&str> = panel.facts[..SCENE_DECIDED.len()]
            .iter()
            .map(|f| f.name.as_str())
            .collect();
        assert_eq!(first, SCENE_DECIDED);
        // The shadow map's size is the scene's default but a quality setting: a control.
        assert_eq!(group_with(&panel, "shadow.size"), Some("shadow map"));
    }

    #[test]
    fn the_variant_decides_its_switches() {
        let (_, epipolar) = frame_panel("spot_colonnade", "epipolar");
        for name in ["brute_force", "method", "use_trees"] {
            assert_eq!(
                fact(&epipolar, name).map(|f| f.by),
                Some(DecidedBy::Variant)
            );
        }
        assert_eq!(fact(&epipolar, "use_trees").unwrap().text, "yes");
        assert_eq!(fact(&epipolar, "method").unwrap().text, "0");
        // The froxel grid's variant leaves the trees alone: a control there.
        let (_, froxel) = frame_panel("spot_colonnade", "froxel");
        assert_eq!(fact(&froxel, "method").unwrap().text, "1");
        assert_eq!(fact(&froxel, "temporal").unwrap().text, "no");
        assert_eq!(group_with(&froxel, "use_trees"), Some("min/max trees"));
        // An uncoloured variant turns the scene's glass off: its fact then.
        let (_, glass) = frame_panel("stained_glass", "epipolar_uncolored");
        let colored = fact(&glass, "colored_shafts").unwrap();
        assert_eq!(
            (colored.by, colored.text.as_str()),
            (DecidedBy::Variant, "no")
        );
        let (_, glass) = frame_panel("stained_glass", "epipolar");
        let colored = fact(&glass, "colored_shafts").unwrap();
        assert_eq!(
            (colored.by, colored.text.as_str()),
            (DecidedBy::Scene, "yes")
        );
    }

    #[test]
    fn each_control_lands_in_its_stage_group() {
        let (desc, panel) = frame_panel("spot_colonnade", "epipolar");
        let expected = [
            ("slices", "epipolar sampling"),
            ("samples", "epipolar sampling"),
            ("refine_threshold", "epipolar sampling"),
            ("work_list", "epipolar sampling"),
            ("minmax_res", "min/max trees"),
            ("max_step", "min/max trees"),
            ("minmax_build", "min/max trees"),
            ("shadow.size", "shadow map"),
            ("cascades", "cascaded shadow map"),
            ("cascade.first", "cascaded shadow map"),
            ("table.size", "point-light table"),
            ("froxel.tile", "froxel grid"),
            ("froxel.temporal", "froxel grid"),
            ("march.steps", "march"),
            ("march_half", "march"),
            ("brute.substeps", "brute force"),
            ("raster", "scene passes"),
            ("light_color.mips", "scene passes"),
        ];
        for (name, group) in expected {
            assert_eq!(group_with(&panel, name), Some(group), "{name}");
            assert_eq!(group_of(name, &desc), group, "{name}");
        }
        // Groups in the table's order, each once; the sampling group in its listed order.
        let titles: Vec<&str> = panel.groups.iter().map(|g| g.title.as_str()).collect();
        let order: Vec<usize> = titles
            .iter()
            .map(|t| {
                GROUPS
                    .iter()
                    .position(|(g, _)| g == t)
                    .expect("a known group")
            })
            .collect();
        assert!(order.windows(2).all(|w| w[0] < w[1]), "{titles:?}");
        let sampling: Vec<&str> = panel.groups[0]
            .controls
            .iter()
            .map(|c| c.name.as_str())
            .collect();
        assert_eq!(&sampling[..3], ["slices", "samples", "initial_step"]);
        // Every parameter but the host's and the light copies' own is shown once: as a fact
        // or a control.
        for name in desc.params.keys().filter(|n| !n.contains('/')) {
            let shown = usize::from(fact(&panel, name).is_some())
                + panel
                    .groups
                    .iter()
                    .flat_map(|g| &g.controls)
                    .filter(|c| &c.name == name)
                    .count();
            let expected = usize::from(!HOST_SET.contains(&name.as_str()));
            assert_eq!(shown, expected, "{name}");
        }
        // Ranges come along.
        let slices = panel.groups[0].controls.iter().find(|c| c.name == "slices");
        let slices = slices.expect("slices");
        assert_eq!(
            (slices.min, slices.max, slices.integer),
            (Some(1.0), None, true)
        );
    }

    #[test]
    fn a_custom_graphs_parameters_group_under_its_file() {
        let root = repo();
        let desc = epigraph_graph::load(&root.join("examples/custom_graph/bloom.ron"))
            .unwrap_or_else(|e| panic!("{e}"));
        let values: BTreeMap<String, f64> = desc.params.keys().map(|k| (k.clone(), 1.0)).collect();
        let variant = Variant::by_name("epipolar").unwrap();
        let panel = panel(&desc, &values, variant);
        assert!(panel.facts.is_empty());
        let titles: Vec<&str> = panel.groups.iter().map(|g| g.title.as_str()).collect();
        assert_eq!(titles, ["bloom"]);
        let names: Vec<&str> = panel.groups[0]
            .controls
            .iter()
            .map(|c| c.name.as_str())
            .collect();
        assert_eq!(names, ["height", "radius", "width"]);
    }
}
