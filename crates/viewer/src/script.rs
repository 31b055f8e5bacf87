//! The script file: steps the viewer runs at given frames, read with positioned errors.

use epigraph_source::{parse_ron, read_text, Location, PathSeg, SourceMap};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// A script: its steps in file order, each run at the start of its frame.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct ScriptFile {
    steps: Vec<StepFile>,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct StepFile {
    frame: usize,
    #[serde(rename = "do")]
    action: Action,
}

/// What a step does.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub enum Action {
    /// Puts the eye at `position`, looking at `target`.
    Camera {
        /// Eye position.
        position: [f64; 3],
        /// The point looked at.
        target: [f64; 3],
    },
    /// Moves the selected light ([`Action::SelectLight`], else the first): a point or spot
    /// light (and its target) by `by`; turns a directional light's direction by `by` (x: yaw,
    /// y: pitch, in radians; z unused).
    MoveLight {
        /// The offset.
        by: [f64; 3],
    },
    /// Selects light k (0-based, in the scene file's order) as the one `MoveLight` and the
    /// keys move; a k the scene has no light for is an error at the step.
    SelectLight(usize),
    /// Sets a graph parameter (over the profile and `--set`).
    Set {
        /// Parameter name.
        name: String,
        /// Its value.
        value: f64,
    },
    /// Shows a debug view by name, or the frame again with `None`.
    DebugView(Option<String>),
    /// Switches the variant.
    Variant(String),
    /// Switches the profile.
    Profile(String),
    /// Resizes the window (the plan follows).
    Resize(u32, u32),
    /// Replaces the first occurrence of `find` by `replace` in `file` (or writes `replace` as
    /// the whole file when `find` is empty), then waits until the reload it triggers has been
    /// applied or has failed.
    Edit {
        /// The file, relative to the script's directory unless absolute.
        file: PathBuf,
        /// Text to find; empty: replace the whole file.
        #[serde(default)]
        find: String,
        /// Text written instead.
        replace: String,
    },
    /// Writes the current frame to a PNG.
    Screenshot(PathBuf),
}

/// One step: when, what, and where the file wrote it (for errors found while running it).
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// Frame index (0-based) at whose start it runs.
    pub frame: usize,
    /// The action.
    pub action: Action,
    /// `file:line:column` of the step.
    pub at: String,
    /// The same as a location, the origin of what the step sets.
    pub location: Location,
}

/// Reads a script; steps come out sorted by frame (file order among equals). Paths in
/// `Edit` and `Screenshot` are made relative to the script's directory.
pub fn load_script(path: &Path) -> Result<Vec<Step>, String> {
    let src = read_text(path).map_err(|e| e.to_string())?;
    let file: ScriptFile = parse_ron(path, &src).map_err(|e| e.to_string())?;
    let map = SourceMap::build(&src);
    let dir = path.parent().unwrap_or(Path::new(""));
    let mut steps: Vec<Step> = file
        .steps
        .into_iter()
        .enumerate()
        .map(|(i, s)| {
            let seg = [PathSeg::Field("steps".into()), PathSeg::Index(i)];
            let (line, column) = map.locate_nearest(&seg);
            Step {
                frame: s.frame,
                action: relative_to(dir, s.action),
                at: format!("{}:{line}:{column}", path.display()),
                location: Location {
                    file: path.to_path_buf(),
                    line,
                    column,
                },
            }
        })
        .collect();
    steps.sort_by_key(|s| s.frame);
    Ok(steps)
}

fn relative_to(dir: &Path, action: Action) -> Action {
    match action {
        Action::Edit {
            file,
            find,
            replace,
        } => Action::Edit {
            file: dir.join(file),
            find,
            replace,
        },
        Action::Screenshot(path) => Action::Screenshot(dir.join(path)),
        other => other,
    }
}

/// Applies an `Edit`'s text change; an error at the step when the file cannot be read or
/// `find` is not in it.
pub fn apply_edit(at: &str, file: &Path, find: &str, replace: &str) -> Result<(), String> {
    let fail = |what: String| format!("{at}: {what}");
    let text = if find.is_empty() {
        replace.to_owned()
    } else {
        let old = std::fs::read_to_string(file)
            .map_err(|e| fail(format!("cannot read {}: {e}", file.display())))?;
        if !old.contains(find) {
            return Err(fail(format!("{:?} is not in {}", find, file.display())));
        }
        old.replacen(find, replace, 1)
    };
    std::fs::write(file, text).map_err(|e| fail(format!("cannot write {}: {e}", file.display())))
}

/// An error of a step that was read but could not run, at the step.
pub fn step_error(step: &Step, message: impl std::fmt::Display) -> String {
    format!("{}: {message}", step.at)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(name: &str, text: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("epigraph-script-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path
    }

    #[test]
    fn steps_are_sorted_by_frame_and_positioned() {
        let path = write(
            "sorted.ron",
            "(steps: [\n  (frame: 5, do: Screenshot(\"a.png\")),\n  (frame: 1, do: Resize(8, 4)),\n])",
        );
        let steps = load_script(&path).unwrap();
        assert_eq!(steps[0].action, Action::Resize(8, 4));
        assert!(steps[0].at.ends_with(":3:3"), "{}", steps[0].at);
        let dir = path.parent().unwrap();
        assert_eq!(steps[1].action, Action::Screenshot(dir.join("a.png")));
    }

    #[test]
    fn a_typo_is_a_positioned_error() {
        let path = write("typo.ron", "(steps: [\n  (frame: 1, do: Resise(8, 4)),\n])");
        let err = load_script(&path).unwrap_err();
        assert!(err.starts_with(&format!("{}:2:", path.display())), "{err}");
    }

    #[test]
    fn a_light_is_selected_by_its_index() {
        let path = write(
            "select.ron",
            "(steps: [\n  (frame: 1, do: SelectLight(2)),\n  (frame: 1, do: MoveLight(by: (1.0, 0.0, 0.0))),\n])",
        );
        let steps = load_script(&path).unwrap();
        assert_eq!(steps[0].action, Action::SelectLight(2));
        assert_eq!(
            steps[1].action,
            Action::MoveLight {
                by: [1.0, 0.0, 0.0]
            }
        );
        let negative = write(
            "negative.ron",
            "(steps: [\n  (frame: 1, do: SelectLight(-1)),\n])",
        );
        let err = load_script(&negative).unwrap_err();
        assert!(
            err.starts_with(&format!("{}:2:", negative.display())),
            "{err}"
        );
    }
}
