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
    /// Moves the sun of a scene whose medium is an atmosphere to this many hours after
    /// midnight along its day's path ([`epigraph_frame::FrameDriver::set_time_of_day`]), as
    /// the overlay's slider does; hours outside [0, 24] are an error at the value, a scene
    /// without an atmosphere one at the step.
    TimeOfDay(f64),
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

/// The hours a `TimeOfDay` step (and the overlay's slider) may set.
pub const HOURS: std::ops::RangeInclusive<f64> = 0.0..=24.0;

/// Reads a script; steps come out sorted by frame (file order among equals). Paths in
/// `Edit` and `Screenshot` are made relative to the script's directory. A value no scene
/// could take (a time of day outside [`HOURS`]) is an error at its position.
pub fn load_script(path: &Path) -> Result<Vec<Step>, String> {
    let src = read_text(path).map_err(|e| e.to_string())?;
    let file: ScriptFile = parse_ron(path, &src).map_err(|e| e.to_string())?;
    let map = SourceMap::build(&src);
    check_values(path, &map, &file)?;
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

/// The first out-of-range value of `file`, at its `file:line:column`.
fn check_values(path: &Path, map: &SourceMap, file: &ScriptFile) -> Result<(), String> {
    for (i, step) in file.steps.iter().enumerate() {
        if let Action::TimeOfDay(hours) = step.action {
            if !HOURS.contains(&hours) {
                let seg = [
                    PathSeg::field("steps"),
                    PathSeg::Index(i),
                    PathSeg::field("do"),
                    PathSeg::Index(0),
                ];
                let (line, column) = map.locate_nearest(&seg);
                return Err(format!(
                    "{}:{line}:{column}: time of day {hours} hours is outside [0, 24]",
                    path.display()
                ));
            }
        }
    }
    Ok(())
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

    #[test]
    fn a_time_of_day_is_read_in_hours_and_one_out_of_range_is_an_error_at_its_value() {
        let path = write(
            "hours.ron",
            "(steps: [\n  (frame: 2, do: TimeOfDay(18.5)),\n  (frame: 3, do: TimeOfDay(0)),\n  (frame: 4, do: TimeOfDay(24.0)),\n])",
        );
        let steps = load_script(&path).unwrap();
        let hours: Vec<Action> = steps.into_iter().map(|s| s.action).collect();
        assert_eq!(
            hours,
            [18.5, 0.0, 24.0].map(Action::TimeOfDay).to_vec(),
            "both ends of the day are hours"
        );
        for (name, text) in [
            (
                "late.ron",
                "(steps: [\n  (frame: 1, do: Screenshot(\"a.png\")),\n  (frame: 2, do: TimeOfDay(24.5)),\n])",
            ),
            (
                "early.ron",
                "(steps: [\n (frame: 2, do: TimeOfDay( -0.1 )),\n])",
            ),
            ("nan.ron", "(steps: [(frame: 2, do: TimeOfDay(NaN))])"),
        ] {
            let path = write(name, text);
            let err = load_script(&path).unwrap_err();
            // The value's line and column (1-based), counted here from the text.
            let (row, line) = text
                .lines()
                .enumerate()
                .find(|(_, l)| l.contains("TimeOfDay("))
                .unwrap();
            let after = line.find("TimeOfDay(").unwrap() + "TimeOfDay(".len();
            let value = line[after..].split(')').next().unwrap();
            let column = after + (value.len() - value.trim_start().len()) + 1;
            let hours: f64 = value.trim().parse().unwrap();
            let expected = format!(
                "{}:{}:{column}: time of day {hours} hours is outside [0, 24]",
                path.display(),
                row + 1
            );
            assert_eq!(err, expected, "{name}");
            if name == "late.ron" {
                assert!(err.contains(".ron:3:28: "), "the value, not its step: {err}");
            }
        }
        let words = write(
            "words.ron",
            "(steps: [\n  (frame: 2, do: TimeOfDay(\"noon\")),\n])",
        );
        let err = load_script(&words).unwrap_err();
        assert!(err.starts_with(&format!("{}:2:", words.display())), "{err}");
    }
}
