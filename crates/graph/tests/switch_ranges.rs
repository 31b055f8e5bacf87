//! Switches and method selectors: the shipped graphs declare a range for each, a value out of
//! it is an error naming the parameter, its range and where the value was set (a `--set`, a
//! subgraph mapping in the host), also where another override replaces it; a graph whose
//! `enabled_if` or define uses a parameter as a switch or selector without a range does not
//! load.

use epigraph_graph::{compile, load, load_and_compile, load_str, ParamSet};
use std::path::{Path, PathBuf};

fn root(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel)
}

fn set(arg: &str) -> ParamSet {
    let mut s = ParamSet::default();
    s.parse_set(arg).unwrap_or_else(|e| panic!("{e}"));
    s
}

/// The one error of `errors`: where and what.
fn only(errors: &epigraph_graph::Errors) -> (String, u32, u32, String) {
    assert_eq!(errors.list().len(), 1, "{errors}");
    let e = &errors.list()[0];
    let file = e.location.file.display().to_string();
    (file, e.location.line, e.location.column, e.message.clone())
}

/// Where the shipped graph `file` declares the range of `name`: `file:line:column` of its `(`.
fn range_at(file: &str, name: &str) -> String {
    let path = root(file);
    let text = std::fs::read_to_string(&path).expect("reads");
    let key = format!("\"{name}\": (min");
    let index = text.find(&key).expect("declared there") + key.len() - "(min".len();
    let line = text[..index].matches('\n').count() + 1;
    let column = index - text[..index].rfind('\n').map_or(0, |n| n + 1) + 1;
    format!("{}:{line}:{column}", path.display())
}

#[test]
fn the_three_switch_and_selector_examples_are_refused_at_the_set() {
    let graph = root("graphs/frame.ron");
    let desc = load(&graph).unwrap_or_else(|e| panic!("{e}"));
    let trees = range_at("graphs/epipolar.ron", "use_trees");
    let method = range_at("graphs/frame.ron", "method");
    let cases = [
        (
            "use_trees=-1",
            format!(
                "parameter `use_trees` is -1 (set): expected a whole number from 0 to 1 (its \
                 range, declared at {trees})"
            ),
        ),
        (
            "use_trees=3.5",
            format!(
                "parameter `use_trees` is 3.5 (set): expected a whole number from 0 to 1 (its \
                 range, declared at {trees})"
            ),
        ),
        (
            "method=1e9",
            format!(
                "parameter `method` is 1000000000 (set): expected a whole number from 0 to 2 \
                 (its range, declared at {method})"
            ),
        ),
    ];
    for (arg, message) in cases {
        // The compiler refuses the value that wins ...
        let errors = load_and_compile(&graph, &set(arg)).expect_err(arg);
        assert_eq!(
            only(&errors),
            ("--set".into(), 1, 1, message.clone()),
            "{arg}"
        );
        // ... and a host refuses it where its own switches replace it.
        let errors = set(arg).check_ranges(&desc).expect_err(arg);
        assert_eq!(only(&errors), ("--set".into(), 1, 1, message), "{arg}");
    }
}

#[test]
fn values_inside_the_ranges_still_compile() {
    let graph = root("graphs/frame.ron");
    let desc = load(&graph).unwrap_or_else(|e| panic!("{e}"));
    for arg in [
        "use_trees=0",
        "use_trees=1",
        "method=2",
        "march_half=1",
        "froxel.temporal=1",
    ] {
        set(arg)
            .check_ranges(&desc)
            .unwrap_or_else(|e| panic!("{arg}: {e}"));
        load_and_compile(&graph, &set(arg)).unwrap_or_else(|e| panic!("{arg}: {e}"));
    }
    // A parameter the graph does not declare is the compiler's to report, not the range's.
    assert!(set("nope=7").check_ranges(&desc).is_ok());
}

/// Every switch and selector an `enabled_if` of the shipped graphs reads declares a whole
/// number range from 0: the loader's rule, checked here on each file alone.
#[test]
fn every_shipped_graph_loads_alone_with_its_switch_ranges() {
    for file in [
        "graphs/frame.ron",
        "graphs/epipolar.ron",
        "graphs/froxel.ron",
        "graphs/march.ron",
        "graphs/brute_force.ron",
        "graphs/min_max_levels.ron",
    ] {
        let desc = load(&root(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        for name in [
            "use_trees",
            "method",
            "brute_force",
            "temporal",
            "colored_shafts",
            "point_light",
            "shadow_casters",
            "raster",
            "froxel.temporal",
            "march_half",
            "minmax_build",
        ] {
            if let Some(range) = desc.ranges.get(name) {
                let r = &range.value;
                assert!(
                    r.integer && r.min == Some(0.0) && r.max.is_some(),
                    "{file} {name}"
                );
            }
        }
    }
}

/// A graph of one pass writing one exported buffer, enabled by `condition` (a field of
/// the pass: `enabled_if: "..."` or `defines: {..}`).
fn graph(params: &str, ranges: &str, condition: &str) -> String {
    format!(
        r#"(
    version: 1,
    params: {{ {params} }},
    ranges: {{ {ranges} }},
    buffers: [(name: "b", size: "n * 4")],
    exports: ["b"],
    passes: [
        (name: "p", kind: Compute(dispatch: Groups("n", 1, 1)), shader: "s.wgsl", entry: "main",
         uses: [StorageWrite("b")], {condition}),
    ],
)"#
    )
}

fn child() -> String {
    graph(
        r#""n": 4, "mode": 0, "on": 1"#,
        r#""mode": (min: 0, max: 2, integer: true), "on": (min: 0, max: 1, integer: true)"#,
        r#"enabled_if: "on && mode != 2""#,
    )
}

fn host(mapping: &str) -> String {
    format!(
        r#"(
    version: 1,
    params: {{ "k": 1 }},
    subgraphs: [(name: "c", file: "child.ron", params: {{ {mapping} }}, exports: {{ "b": "out" }})],
    exports: ["out"],
)"#
    )
}

fn host_dir(test: &str, mapping: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("epigraph-switch-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("temp dir");
    std::fs::write(d.join("child.ron"), child()).expect("writes");
    std::fs::write(d.join("host.ron"), host(mapping)).expect("writes");
    d
}

#[test]
fn a_subgraph_parameter_out_of_range_is_refused_at_the_host_mapping() {
    let d = host_dir("mapping", r#""mode": "k + 2.5""#);
    let errors = load_and_compile(&d.join("host.ron"), &ParamSet::default()).expect_err("range");
    let (file, line, column, message) = only(&errors);
    assert_eq!(
        (file, line, column),
        (d.join("host.ron").display().to_string(), 4, 67),
        "{message}"
    );
    assert_eq!(
        message,
        format!(
            "parameter `mode` is 3.5 (its default): expected a whole number from 0 to 2 (its \
             range, declared at {}:4:23)",
            d.join("child.ron").display()
        )
    );
    // Through the host, a --set of the child's switch is held to the child's range.
    let d = host_dir("set", r#""mode": 1"#);
    let errors = load_and_compile(&d.join("host.ron"), &set("on=2")).expect_err("range");
    let (file, _, _, message) = only(&errors);
    assert_eq!(file, "--set");
    assert!(
        message.starts_with("parameter `on` is 2 (set): expected a whole number from 0 to 1"),
        "{message}"
    );
    load_and_compile(&d.join("host.ron"), &set("on=1")).unwrap_or_else(|e| panic!("{e}"));
}

/// A graph whose only range is `n`'s, its pass enabled by `condition`.
fn unranged(condition: &str) -> String {
    graph(
        r#""n": 4, "on": 1, "mode": 0, "w": 8"#,
        r#""n": (min: 1, integer: true)"#,
        condition,
    )
}

fn unranged_error(condition: &str) -> (u32, u32, String) {
    let src = unranged(&format!("enabled_if: \"{condition}\""));
    let errors = load_str(Path::new("t.ron"), &src).expect_err("unranged switch");
    let (_, line, column, message) = only(&errors);
    (line, column, message)
}

#[test]
fn a_switch_without_a_range_does_not_load() {
    let (line, column, message) = unranged_error("w > 4 && on");
    assert_eq!((line, column), (9, 59), "{message}");
    assert_eq!(
        message,
        "parameter `on` is used as a switch in `enabled_if` of pass `p` but declares no range \
         (add `\"on\": (min: 0, max: 1, integer: true)` to `ranges`)"
    );
}

#[test]
fn a_selector_without_a_range_does_not_load() {
    let (line, column, message) = unranged_error("mode == 1");
    assert_eq!((line, column), (9, 50), "{message}");
    assert_eq!(
        message,
        "parameter `mode` is used as a selector in `enabled_if` of pass `p` but declares no \
         range (add `\"mode\": (min: 0, max: its largest value, integer: true)` to `ranges`)"
    );
}

#[test]
fn a_define_reads_its_parameter_as_a_switch() {
    let src = unranged(r#"defines: { "ON": "on" }"#);
    let errors = load_str(Path::new("t.ron"), &src).expect_err("unranged define");
    let (_, _, _, message) = only(&errors);
    assert!(
        message.starts_with("parameter `on` is used as a switch in the define `ON` of pass `p`"),
        "{message}"
    );
}

#[test]
fn sizes_and_order_comparisons_need_no_range() {
    let src = unranged(r#"enabled_if: "w > 4 && n >= 2""#);
    let desc = load_str(Path::new("t.ron"), &src).unwrap_or_else(|e| panic!("{e}"));
    compile(&desc, &ParamSet::default()).unwrap_or_else(|e| panic!("{e}"));
    // A name the graph does not declare is the compiler's error, not the range rule's.
    let src = unranged(r#"enabled_if: "use_tres""#);
    let desc = load_str(Path::new("t.ron"), &src).unwrap_or_else(|e| panic!("{e}"));
    let errors = compile(&desc, &ParamSet::default()).expect_err("unknown");
    assert!(
        errors.to_string().contains("unknown parameter `use_tres`"),
        "{errors}"
    );
}
