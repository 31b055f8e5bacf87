//! Declared parameter ranges: an override or default outside one is an error at the
//! override, naming the range and where it was declared; the shipped graphs' ranges hold.

use epigraph_graph::{compile, load_and_compile, load_str, ParamSet};
use std::path::{Path, PathBuf};

const GRAPH: &str = r#"(
    version: 1,
    params: { "n": 4, "t": 0.5, "on": 1, "half": "n / 8" },
    ranges: {
        "n": (min: 1, integer: true),
        "t": (min: 0),
        "on": (min: 0, max: 1, integer: true),
        "half": (min: 1),
    },
    buffers: [(name: "b", size: "n * 4")],
    exports: ["b"],
    passes: [
        (name: "p", kind: Compute(dispatch: Groups("n", 1, 1)), shader: "s.wgsl", entry: "main",
         uses: [StorageWrite("b")]),
    ],
)"#;

fn root(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel)
}

/// The one error compiling GRAPH under `set` gives: line, column and message.
fn one_error(set: &ParamSet) -> (String, u32, u32, String) {
    let desc = load_str(Path::new("t.ron"), GRAPH).unwrap_or_else(|e| panic!("{e}"));
    let errors = compile(&desc, set).expect_err("expected an error");
    assert_eq!(errors.list().len(), 1, "{errors}");
    let e = &errors.list()[0];
    let file = e.location.file.display().to_string();
    (file, e.location.line, e.location.column, e.message.clone())
}

fn set(arg: &str) -> ParamSet {
    let mut s = ParamSet::default();
    s.parse_set(arg).unwrap_or_else(|e| panic!("{e}"));
    s
}

#[test]
fn a_set_below_the_minimum_is_an_error_at_the_set() {
    let (file, line, column, message) = one_error(&set("t=-1").merged(&set("n=8")));
    assert_eq!((file.as_str(), line, column), ("--set", 1, 1));
    assert_eq!(
        message,
        "parameter `t` is -1 (set): expected at least 0 (its range, declared at t.ron:6:14)"
    );
}

#[test]
fn a_fraction_of_a_whole_number_parameter() {
    let (file, line, column, message) = one_error(&set("n=8.5"));
    assert_eq!((file.as_str(), line, column), ("--set", 1, 1));
    assert!(message.starts_with("parameter `n` is 8.5 (set): expected a whole number at least 1"));
}

#[test]
fn a_boolean_outside_zero_and_one() {
    let (_, _, _, message) = one_error(&set("on=2").merged(&set("n=8")));
    assert_eq!(
        message,
        "parameter `on` is 2 (set): expected a whole number from 0 to 1 (its range, declared at \
         t.ron:7:15)"
    );
}

#[test]
fn a_default_outside_its_range_is_an_error_at_the_default() {
    let (file, line, column, message) = one_error(&ParamSet::default());
    assert_eq!((file.as_str(), line, column), ("t.ron", 3, 51));
    assert_eq!(
        message,
        "parameter `half` is 0.5 (its default): expected at least 1 (its range, declared at \
         t.ron:8:17)"
    );
}

#[test]
fn a_range_of_an_undeclared_parameter() {
    let src = GRAPH.replace("\"half\": (min: 1),", "\"nope\": (min: 1),");
    let desc = load_str(Path::new("t.ron"), &src).unwrap_or_else(|e| panic!("{e}"));
    let errors = compile(&desc, &ParamSet::default()).expect_err("expected an error");
    let e = &errors.list()[0];
    assert_eq!((e.location.line, e.location.column), (8, 17), "{errors}");
    assert_eq!(
        e.message,
        "range of unknown parameter `nope` (declare it in `params`)"
    );
}

#[test]
fn refine_threshold_below_zero_names_the_epipolar_range() {
    let graph = root("graphs/frame.ron");
    let errors = load_and_compile(&graph, &set("refine_threshold=-1")).expect_err("an error");
    assert_eq!(errors.list().len(), 1, "{errors}");
    let e = &errors.list()[0];
    assert_eq!(e.location.file, Path::new("--set"));
    assert!(
        e.message.starts_with(
            "parameter `refine_threshold` is -1 (set): expected at least 0 (its range, declared at "
        ),
        "{}",
        e.message
    );
    assert!(e.message.contains("epipolar.ron:"), "{}", e.message);
}

#[test]
fn every_profile_of_the_shipped_graphs_is_in_range() {
    let profiles = root("graphs/profiles.ron");
    for name in ParamSet::profile_names(&profiles).unwrap_or_else(|e| panic!("{e}")) {
        let set = ParamSet::profile(&profiles, &name).unwrap_or_else(|e| panic!("{e}"));
        for graph in [
            "graphs/frame.ron",
            "graphs/epipolar.ron",
            "graphs/brute_force.ron",
        ] {
            load_and_compile(&root(graph), &set).unwrap_or_else(|e| panic!("{graph} {name}: {e}"));
        }
    }
}
