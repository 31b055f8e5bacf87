//! A subgraph repeated once per index value: each copy with its own prefix, its own (local)
//! parameters and uniform blocks, the shared parameters reaching every copy, and the copies'
//! transients aliased from one copy to the next.

mod common;

use common::pos;
use epigraph_graph::plan::{Pass, Plan, UniformRef};
use epigraph_graph::{compile, load, Errors, GraphDesc, ParamSet};
use std::path::{Path, PathBuf};

/// Writes the files of one test into a fresh directory; returns the path of the first.
fn graphs(test: &str, files: &[(&str, &str)]) -> PathBuf {
    let d = std::env::temp_dir().join(format!("epigraph-repeat-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("temp dir");
    for (name, text) in files {
        std::fs::write(d.join(name), text).expect("write");
    }
    d.join(files[0].0)
}

/// One light's work: `on` where its flag is set, `off` (through `derived`) where it is not,
/// then `finish` into its export.
const CHILD: &str = r#"(
    version: 1,
    params: { "flag": 0, "derived": "!flag", "twice": "derived * 2", "size": 16,
              "plain": "size * 2" },
    ranges: { "flag": (min: 0, max: 1, integer: true), "derived": (min: 0, max: 1, integer: true) },
    uniforms: ["light"],
    textures: [
        (name: "scratch", format: "r32float", width: "size", height: "size"),
        (name: "result", format: "rgba16float", width: "size", height: "size"),
    ],
    exports: ["result"],
    passes: [
        (name: "on", kind: Compute(dispatch: Threads("size", "size", 1)), shader: "c.wgsl",
         entry: "on", uses: [Uniform("light"), StorageWrite("scratch")], enabled_if: "flag"),
        (name: "off", kind: Compute(dispatch: Threads("size", "twice", 1)), shader: "c.wgsl",
         entry: "off", uses: [StorageWrite("scratch")], enabled_if: "derived"),
        (name: "finish", kind: Compute(dispatch: Threads("size", "size", 1)), shader: "c.wgsl",
         entry: "finish", uses: [Sampled("scratch"), StorageWrite("result")]),
    ],
)"#;

/// Three copies of the child, bit `i` of `mask` their flag, each export added into `acc`.
const ROOT: &str = r#"(
    version: 1,
    params: { "mask": 5 },
    ranges: { "mask": (min: 0, max: 7, integer: true) },
    textures: [(name: "acc", format: "rgba16float", width: "size", height: "size")],
    exports: ["acc"],
    subgraphs: [
        (name: "sub_{i}", file: "child.ron", repeat: (index: "i", from: 0, to: 2),
         uniforms: { "light": "light{i}" },
         params: { "flag": "floor(mask / pow(2, i)) % 2" },
         exports: { "result": "out_{i}" }),
    ],
    passes: [
        (name: "add_0", kind: Render(vertices: 3, blend: Additive), shader: "a.wgsl",
         vertex_entry: "vs", entry: "fs", uses: [Sampled("out_0"), Color("acc", Clear(0, 0, 0, 0))]),
        (name: "add_1", kind: Render(vertices: 3, blend: Additive), shader: "a.wgsl",
         vertex_entry: "vs", entry: "fs", uses: [Sampled("out_1"), Color("acc", Load)]),
        (name: "add_2", kind: Render(vertices: 3, blend: Additive), shader: "a.wgsl",
         vertex_entry: "vs", entry: "fs", uses: [Sampled("out_2"), Color("acc", Load)]),
    ],
)"#;

fn three_lights(test: &str, root: &str) -> Result<GraphDesc, Errors> {
    load(&graphs(test, &[("root.ron", root), ("child.ron", CHILD)]))
}

fn pass<'a>(plan: &'a Plan, name: &str) -> &'a Pass {
    let found = plan.passes.iter().find(|p| p.name == name);
    found.unwrap_or_else(|| panic!("no live pass `{name}`"))
}

/// The value of parameter `name` in copies 0, 1 and 2.
fn per_copy(plan: &Plan, name: &str) -> Vec<Option<f64>> {
    let value = |i: usize| plan.params.get(&format!("sub_{i}/{name}")).copied();
    (0..3).map(value).collect()
}

fn pass_names(plan: &Plan) -> Vec<&str> {
    plan.passes.iter().map(|p| p.name.as_str()).collect()
}

#[test]
fn each_copy_picks_its_passes_from_its_own_parameters() {
    let desc = three_lights("local", ROOT).expect("loads");
    // Mask 5: copies 0 and 2 have their flag set; the host's size reaches every copy.
    let plan = compile(&desc, &ParamSet::default().with("size", 8.0)).expect("compiles");
    assert_eq!(
        pass_names(&plan),
        [
            "sub_0/on",
            "sub_0/finish",
            "add_0",
            "sub_1/off",
            "sub_1/finish",
            "add_1",
            "sub_2/on",
            "sub_2/finish",
            "add_2"
        ]
    );
    let param = |name: &str| plan.params.get(name).copied();
    assert_eq!(per_copy(&plan, "flag"), [Some(1.0), Some(0.0), Some(1.0)]);
    // Only the copies declare the flag: there is no shared one.
    assert_eq!(param("flag"), None);
    assert_eq!(param("size"), Some(8.0));
    for i in 0..3 {
        let scratch = plan.resource(&format!("sub_{i}/scratch")).expect("scratch");
        assert_eq!(scratch.bytes, 8 * 8 * 4, "copy {i}");
    }
    // Copy 1 dispatches `size` by `twice` threads, its own 2 * !flag.
    assert_eq!(
        pass(&plan, "sub_1/off").dispatch_at[1].text,
        "sub_1/twice",
        "the expression reads the copy's own parameter"
    );
}

#[test]
fn defaults_that_read_a_local_parameter_are_local_too() {
    let desc = three_lights("transitive", ROOT).expect("loads");
    let plan = compile(&desc, &ParamSet::default()).expect("compiles");
    let param = |name: &str| plan.params.get(name).copied();
    // `derived` is `!flag`, `twice` is `derived * 2`: both the copy's own.
    assert_eq!(
        per_copy(&plan, "derived"),
        [Some(0.0), Some(1.0), Some(0.0)]
    );
    assert_eq!(per_copy(&plan, "twice"), [Some(0.0), Some(2.0), Some(0.0)]);
    // `plain` reads only the shared `size`: one shared parameter.
    assert_eq!(param("plain"), Some(32.0));
    assert_eq!(param("sub_0/plain"), None);
    // The child's ranges hold for each copy, under its name.
    assert!(desc.ranges.contains_key("sub_1/derived"));
    assert!(!desc.ranges.contains_key("derived"));
}

#[test]
fn a_host_override_of_a_local_parameter_reaches_that_copy_alone() {
    let desc = three_lights("override", ROOT).expect("loads");
    let mut set = ParamSet::default();
    set.parse_set("sub_1/flag=1").expect("parses");
    let plan = compile(&desc, &set).expect("compiles");
    let live: Vec<&str> = pass_names(&plan)
        .into_iter()
        .filter(|n| n.ends_with("/on") || n.ends_with("/off"))
        .collect();
    assert_eq!(live, ["sub_0/on", "sub_1/on", "sub_2/on"]);
    assert_eq!(plan.params["sub_1/derived"], 0.0);
    // Out of its range, the override is refused at `--set` naming the child's range.
    let mut set = ParamSet::default();
    set.parse_set("sub_1/flag=2").expect("parses");
    let e = compile(&desc, &set).expect_err("out of range");
    assert!(
        e.to_string().starts_with(
            "--set:1:1: parameter `sub_1/flag` is 2 (set): expected a whole number from 0 to 1"
        ),
        "{e}"
    );
}

#[test]
fn the_copies_transients_share_one_copys_memory() {
    let desc = three_lights("alias", ROOT).expect("loads");
    let plan = compile(&desc, &ParamSet::default().with("size", 8.0)).expect("compiles");
    // Each copy: scratch r32float 8x8 (256 bytes) and its export rgba16float 8x8 (512 bytes),
    // dead once `add_i` has read it; `acc` (512 bytes) is exported.
    assert_eq!(plan.memory.requested_bytes, 3 * (256 + 512) + 512);
    assert_eq!(plan.memory.allocated_bytes, (256 + 512) + 512);
    let residents = |name: &str| -> Vec<String> {
        let r = plan.resource(name).expect("resource");
        let slot = plan
            .texture_slots
            .iter()
            .find(|s| s.residents.contains(&r.id))
            .expect("slot");
        slot.residents
            .iter()
            .map(|id| plan.resources[id.0 as usize].name.clone())
            .collect()
    };
    assert_eq!(
        residents("sub_0/scratch"),
        ["sub_0/scratch", "sub_1/scratch", "sub_2/scratch"]
    );
    assert_eq!(residents("out_1"), ["out_0", "out_1", "out_2"]);
    assert_eq!(residents("acc"), ["acc"]);
}

#[test]
fn each_copy_binds_its_own_uniform_block() {
    let desc = three_lights("uniforms", ROOT).expect("loads");
    let plan = compile(&desc, &ParamSet::default().with("sub_1/flag", 1.0)).expect("compiles");
    let binds = |name: &str| pass(&plan, name).uniforms.clone();
    let light = |block: &str| UniformRef {
        binding: "light".to_owned(),
        block: block.to_owned(),
    };
    assert_eq!(binds("sub_2/on"), [light("light2")]);
    assert_eq!(binds("sub_0/on"), [light("light0")]);
    // The host fills the blocks, not the WGSL name.
    assert_eq!(plan.uniforms, ["light0", "light1", "light2"]);
    // Copy 1's `on` is culled by default: its block is not asked for.
    let plan = compile(&desc, &ParamSet::default()).expect("compiles");
    assert_eq!(plan.uniforms, ["light0", "light2"]);
}

#[test]
fn uniform_mappings_reach_nested_subgraphs_and_compose() {
    let mid = r#"(
        version: 1,
        uniforms: ["light"],
        textures: [(name: "t", format: "r32float", width: 4)],
        exports: ["t"],
        subgraphs: [(name: "leaf", file: "leaf.ron", uniforms: { "sun": "light" },
                     imports: { "t": "t" })],
        passes: [(name: "m", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "m.wgsl",
                  entry: "m", uses: [Uniform("light"), StorageWrite("t")])],
    )"#;
    let leaf = r#"(
        version: 1,
        uniforms: ["sun", "camera"],
        textures: [(name: "t", format: "r32float", width: 4)],
        imports: ["t"],
        passes: [(name: "l", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "l.wgsl",
                  entry: "l", uses: [Uniform("sun"), Uniform("camera"), StorageReadWrite("t")])],
    )"#;
    let root = r#"(
        version: 1,
        textures: [(name: "sum", format: "r32float", width: 4)],
        exports: ["sum"],
        subgraphs: [(name: "m{k}", file: "mid.ron", repeat: (index: "k", from: 1, to: 2),
                     uniforms: { "light": "lamp{k}" }, exports: { "t": "t{k}" })],
        passes: [
            (name: "a", kind: Copy(from: "t1", to: "sum")),
            (name: "b", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "b.wgsl", entry: "b",
             uses: [Sampled("t2"), StorageReadWrite("sum")]),
        ],
    )"#;
    let files = [("root.ron", root), ("mid.ron", mid), ("leaf.ron", leaf)];
    let desc = load(&graphs("nested", &files)).expect("loads");
    let plan = compile(&desc, &ParamSet::default()).expect("compiles");
    let binds = |name: &str| -> Vec<(String, String)> {
        let pair = |u: &UniformRef| (u.binding.clone(), u.block.clone());
        pass(&plan, name).uniforms.iter().map(pair).collect()
    };
    let pair = |a: &str, b: &str| (a.to_owned(), b.to_owned());
    assert_eq!(binds("m2/m"), [pair("light", "lamp2")]);
    // The leaf's `sun` is the mid's `light`, which copy 2 maps to `lamp2`; `camera` keeps
    // its name.
    assert_eq!(
        binds("m2/leaf/l"),
        [pair("sun", "lamp2"), pair("camera", "camera")]
    );
    assert_eq!(plan.uniforms, ["camera", "lamp1", "lamp2"]);
}

#[test]
fn an_unknown_uniform_mapping_is_an_error_at_the_mapping_once() {
    let root = ROOT.replace("\"light\": \"light{i}\"", "\"ligth\": \"light{i}\"");
    let e = three_lights("unknown_uniform", &root).expect_err("unknown block");
    let (line, column) = pos(&root, "\"light{i}\"");
    let at = |e: &epigraph_graph::GraphError| (e.location.line, e.location.column);
    let unknown: Vec<_> = e
        .list()
        .iter()
        .filter(|e| e.message.contains("ligth"))
        .collect();
    assert_eq!(unknown.len(), 1, "{e}");
    assert_eq!(at(unknown[0]), (line, column));
    assert_eq!(
        unknown[0].message,
        "`ligth` is not a uniform block of child.ron (it declares: light)"
    );
}

/// The errors of `root` with the child, each as line, column and message.
fn errors(test: &str, root: &str) -> Vec<(u32, u32, String)> {
    let e = three_lights(test, root).expect_err("errors");
    e.list()
        .iter()
        .map(|e| (e.location.line, e.location.column, e.message.clone()))
        .collect()
}

#[test]
fn a_bad_repeat_is_an_error_at_the_repeat() {
    let repeat = "repeat: (index: \"i\", from: 0, to: 2)";
    let (line, column) = pos(ROOT, repeat);
    let at = (line, column + "repeat: ".len() as u32);
    for (test, bad, message) in [
        (
            "bad_index",
            "(index: \"2i\", from: 0, to: 2)",
            "repeat index `2i`: expected an identifier",
        ),
        (
            "too_many",
            "(index: \"i\", from: 0, to: 2000)",
            "repeat `i` from 0 to 2000: expected 1 to 1024 values",
        ),
        (
            "none",
            "(index: \"i\", from: 3, to: 2)",
            "repeat `i` from 3 to 2: expected 1 to 1024 values",
        ),
    ] {
        let root = ROOT.replace(repeat, &format!("repeat: {bad}"));
        assert_eq!(errors(test, &root), [(at.0, at.1, message.to_owned())]);
    }
}

#[test]
fn a_repeated_name_without_its_index_is_an_error() {
    let root = ROOT.replace("name: \"sub_{i}\"", "name: \"sub\"");
    let (line, column) = pos(&root, "\"sub\"");
    assert_eq!(
        errors("no_index", &root),
        [(
            line,
            column,
            "subgraph `sub` repeats over `i`: its name must hold `{i}` so that each copy has a \
             prefix of its own"
                .to_owned()
        )]
    );
}

#[test]
fn mapping_errors_of_the_copies_are_reported_once_each() {
    let root = ROOT.replace(
        "\"flag\": \"floor(mask / pow(2, i)) % 2\"",
        "\"flag\": \"i\", \"nope\": \"i\"",
    );
    let (line, column) = pos(&root, "\"i\", \"nope\"");
    let column = column + "\"i\", \"nope\": ".len() as u32;
    assert_eq!(
        errors("once", &root),
        [(
            line,
            column,
            "subgraph `sub_{i}` (child.ron) has no parameter `nope`".to_owned()
        )]
    );
}

#[test]
fn a_slash_between_names_is_one_name() {
    // Outside a copy no parameter is so named: the error says how to divide.
    let desc = epigraph_graph::load_str(
        Path::new("t.ron"),
        r#"(version: 1, params: { "a": 4, "b": "a/a" })"#,
    )
    .expect("loads");
    let e = compile(&desc, &ParamSet::default()).expect_err("unknown");
    assert!(
        e.to_string()
            .contains("unknown parameter `a/a` (a `/` between two names makes one name"),
        "{e}"
    );
}

#[test]
fn repeats_nest_and_an_inner_mapping_reads_the_outer_copys_parameter() {
    let leaf = r#"(
        version: 1,
        params: { "on": 0 },
        ranges: { "on": (min: 0, max: 1, integer: true) },
        textures: [(name: "t", format: "r32float", width: 4, history: true)],
        passes: [
            (name: "w_on", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "w.wgsl",
             entry: "on", uses: [StorageWrite("t")], enabled_if: "on"),
            (name: "w_off", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "w.wgsl",
             entry: "off", uses: [StorageWrite("t")], enabled_if: "!on"),
        ],
    )"#;
    let mid = r#"(
        version: 1,
        params: { "flag": 0 },
        subgraphs: [(name: "in{j}", file: "leaf.ron", repeat: (index: "j", from: 1, to: 2),
                     params: { "on": "flag && j == 2" })],
    )"#;
    let root = r#"(
        version: 1,
        subgraphs: [(name: "o{k}", file: "mid.ron", repeat: (index: "k", from: 1, to: 2),
                     params: { "flag": "k - 1" })],
    )"#;
    let files = [("root.ron", root), ("mid.ron", mid), ("leaf.ron", leaf)];
    let desc = load(&graphs("nested_repeat", &files)).expect("loads");
    let plan = compile(&desc, &ParamSet::default()).expect("compiles");
    assert_eq!(
        pass_names(&plan),
        [
            "o1/in1/w_off",
            "o1/in2/w_off",
            "o2/in1/w_off",
            "o2/in2/w_on"
        ]
    );
    let on: Vec<f64> = ["o1/in1/on", "o1/in2/on", "o2/in1/on", "o2/in2/on"]
        .iter()
        .map(|name| plan.params[*name])
        .collect();
    assert_eq!(on, [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(desc.params["o2/in2/on"].value.text, "o2/flag && (2) == 2");
}
