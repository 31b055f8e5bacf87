//! Subgraph composition, ordering semantics, culling, load/store and usage flags.

use epigraph_graph::plan::{
    Access, BufferUsages, CullReason, Placement, ResourceDesc, TextureUsages,
};
use epigraph_graph::{compile, load, load_str, ParamSet};
use std::path::{Path, PathBuf};

/// A fresh directory for graph files of one test.
fn dir(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("epigraph-graph-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

const CHILD: &str = r#"(
    version: 1,
    params: { "n": 16, "scale": 2 },
    textures: [
        (name: "input", format: "r32float", width: "n"),
        (name: "tmp", format: "r32float", width: "n * scale"),
        (name: "result", format: "r32float", width: "n"),
    ],
    imports: ["input"],
    exports: ["result"],
    passes: [
        (name: "blur", kind: Compute(dispatch: Threads("n", 1, 1)), shader: "c.wgsl", entry: "blur",
         uses: [Sampled("input"), StorageWrite("tmp")]),
        (name: "resolve", kind: Compute(dispatch: Threads("n", 1, 1)), shader: "c.wgsl", entry: "resolve",
         uses: [Sampled("tmp"), StorageWrite("result")]),
    ],
)"#;

fn parent(child_params: &str, imports: &str) -> String {
    format!(
        r#"(
    version: 1,
    params: {{ "n": 8 }},
    textures: [
        (name: "src", format: "r32float", width: "n"),
        (name: "out", format: "r32float", width: "n"),
    ],
    exports: ["out"],
    subgraphs: [
        (name: "post", file: "child.ron", params: {{ {child_params} }},
         imports: {{ {imports} }}, exports: {{ "result": "filtered" }}),
    ],
    passes: [
        (name: "make", kind: Compute(dispatch: Threads("n", 1, 1)), shader: "p.wgsl", entry: "make",
         uses: [StorageWrite("src")]),
        (name: "copy_out", kind: Copy(from: "filtered", to: "out")),
    ],
)"#
    )
}

#[test]
fn subgraph_names_are_prefixed_and_parameters_are_global() {
    let d = dir("compose");
    std::fs::write(d.join("child.ron"), CHILD).expect("write");
    let root = d.join("root.ron");
    std::fs::write(&root, parent("\"scale\": \"n / 2\"", "\"input\": \"src\"")).expect("write");
    let desc = load(&root).expect("loads");
    let plan = compile(&desc, &ParamSet::default()).expect("compiles");
    let names: Vec<&str> = plan.passes.iter().map(|p| p.name.as_str()).collect();
    // The copy is declared before the subgraph but reads its export, so it runs last.
    assert_eq!(names, ["make", "post/blur", "post/resolve", "copy_out"]);
    // The parent's n = 8 wins over the child's 16; the override scale = n / 2 = 4.
    assert_eq!(plan.params["n"], 8.0);
    assert_eq!(plan.params["scale"], 4.0);
    let tmp = plan
        .resources
        .iter()
        .find(|r| r.name == "post/tmp")
        .expect("tmp");
    assert_eq!(tmp.bytes, 8 * 4 * 4);
    let blur = &plan.passes[1];
    assert_eq!(blur.uses[0].local_name, "input");
    assert_eq!(plan.resources[blur.uses[0].resource.0 as usize].name, "src");
    assert!(plan.resources.iter().any(|r| r.name == "filtered"));
    assert!(!plan.resources.iter().any(|r| r.name == "post/input"));
}

#[test]
fn passes_keep_their_stage_through_a_subgraph() {
    let d = dir("stages");
    let child = CHILD.replacen("(name: \"blur\",", "(name: \"blur\", stage: \"filter\",", 1);
    std::fs::write(d.join("child.ron"), child).expect("write");
    let root = d.join("root.ron");
    let src = parent("", "\"input\": \"src\"").replacen(
        "(name: \"make\",",
        "(name: \"make\", stage: \"source\",",
        1,
    );
    std::fs::write(&root, src).expect("write");
    let plan = compile(&load(&root).expect("loads"), &ParamSet::default()).expect("compiles");
    let stages: Vec<(&str, Option<&str>)> = plan
        .passes
        .iter()
        .map(|p| (p.name.as_str(), p.stage.as_deref()))
        .collect();
    assert_eq!(
        stages,
        [
            ("make", Some("source")),
            ("post/blur", Some("filter")),
            ("post/resolve", None),
            ("copy_out", None)
        ]
    );
}

#[test]
fn subgraph_mapping_errors_name_the_line() {
    let d = dir("mapping");
    std::fs::write(d.join("child.ron"), CHILD).expect("write");
    let root = d.join("root.ron");
    let src = parent("\"nope\": 1", "\"inptu\": \"src\"");
    std::fs::write(&root, &src).expect("write");
    let e = load(&root).expect_err("errors");
    let text: Vec<String> = e.list().iter().map(|e| e.to_string()).collect();
    let r = root.display();
    assert_eq!(
        text,
        [
            format!("{r}:11:30: `inptu` is not an import of child.ron (it imports: input)"),
            format!("{r}:10:9: subgraph `post` leaves its import `input` unmapped (add it to `imports`)"),
            format!("{r}:10:61: subgraph `post` (child.ron) has no parameter `nope`"),
        ]
    );
}

#[test]
fn subgraph_import_format_must_match() {
    let d = dir("format");
    std::fs::write(d.join("child.ron"), CHILD).expect("write");
    let root = d.join("root.ron");
    let src = parent("", "\"input\": \"src\"").replacen(
        "(name: \"src\", format: \"r32float\"",
        "(name: \"src\", format: \"r32uint\"",
        1,
    );
    std::fs::write(&root, &src).expect("write");
    let e = compile(&load(&root).expect("loads"), &ParamSet::default()).expect_err("mismatch");
    let c = d.join("child.ron");
    assert_eq!(
        e.to_string(),
        format!(
            "{}:11:30: import `input` expects format `r32float` (declared at {}:5:33), but `src` is `r32uint`",
            root.display(),
            c.display()
        )
    );
}

#[test]
fn a_graph_including_itself_is_an_error() {
    let d = dir("cycle");
    let root = d.join("self.ron");
    std::fs::write(
        &root,
        "(version: 1, subgraphs: [(name: \"again\", file: \"self.ron\")])",
    )
    .expect("write");
    let e = load(&root).expect_err("includes itself");
    assert_eq!(e.list().len(), 1);
    assert_eq!(
        (e.list()[0].location.line, e.list()[0].location.column),
        (1, 26)
    );
    assert!(
        e.list()[0]
            .message
            .starts_with("subgraph includes itself: "),
        "{e}"
    );
}

fn plan_of(src: &str) -> epigraph_graph::plan::Plan {
    let desc = load_str(Path::new("t.ron"), src).expect("loads");
    compile(&desc, &ParamSet::default()).unwrap_or_else(|e| panic!("{e}"))
}

const DRAW: &str = r#"(
    version: 1,
    textures: [
        (name: "color", format: "rgba8unorm", width: 4, height: 4),
        (name: "depth", format: "depth32float", width: 4, height: 4),
        (name: "final", format: "rgba8unorm", width: 4, height: 4),
        (name: "unused", format: "rgba8unorm", width: 4, height: 4),
    ],
    buffers: [(name: "args", size: 16)],
    exports: ["final"],
    passes: [
        (name: "scene", kind: Fullscreen, shader: "s.wgsl", entry: "fs",
         uses: [Color("color", Clear(0, 0, 0, 1)), Depth("depth", Clear(1.0), ReadWrite)]),
        (name: "overlay", kind: Fullscreen, shader: "s.wgsl", entry: "fs",
         uses: [Color("color", Load), Depth("depth", Load, ReadOnly)]),
        (name: "debug", kind: Fullscreen, shader: "s.wgsl", entry: "fs",
         uses: [Sampled("depth"), Color("unused", Clear(0, 0, 0, 0))]),
        (name: "args", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "s.wgsl", entry: "cs",
         uses: [StorageWrite("args")]),
        (name: "post", kind: Compute(dispatch: Indirect("args", 0)), shader: "s.wgsl", entry: "cs",
         uses: [Sampled("color"), StorageWrite("final")]),
    ],
)"#;

#[test]
fn culling_store_flags_and_usage() {
    let plan = plan_of(DRAW);
    let names: Vec<&str> = plan.passes.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["scene", "overlay", "args", "post"]);
    assert_eq!(plan.culled.len(), 1);
    assert_eq!(plan.culled[0].name, "debug");
    assert_eq!(plan.culled[0].reason, CullReason::NoConsumer);
    // scene's colour and depth are loaded by overlay: stored. overlay's depth is read by
    // nobody after it: discarded; its colour is sampled by post: stored.
    let store = |pass: usize, k: usize| match plan.passes[pass].uses[k].access {
        Access::Color { store, .. } | Access::Depth { store, .. } => store,
        _ => panic!("not an attachment"),
    };
    assert_eq!(
        [store(0, 0), store(0, 1), store(1, 0), store(1, 1)],
        [true, true, true, false]
    );
    let color = &plan.resources[0];
    let ResourceDesc::Texture(t) = &color.desc else {
        panic!("texture")
    };
    assert_eq!(
        t.usage,
        TextureUsages::RENDER_ATTACHMENT | TextureUsages::TEXTURE_BINDING
    );
    let ResourceDesc::Texture(f) = &plan.resources[2].desc else {
        panic!("texture")
    };
    assert_eq!(
        f.usage,
        TextureUsages::STORAGE_BINDING | TextureUsages::COPY_SRC
    );
    let ResourceDesc::Buffer(b) = &plan.resources[4].desc else {
        panic!("buffer")
    };
    assert_eq!(b.usage, BufferUsages::STORAGE | BufferUsages::INDIRECT);
    assert_eq!(plan.resources[3].placement, Placement::Unused);
    assert_eq!(plan.resources[3].lifetime, None);
}

#[test]
fn write_after_read_orders_the_writer_after_its_readers() {
    // `b` reads x; `c` overwrites x and is declared before `b` would naturally go, yet must
    // wait for `b`. The order follows dependencies, with declaration order breaking ties.
    let src = r#"(
        version: 1,
        textures: [
            (name: "x", format: "r32float", width: 4),
            (name: "y", format: "r32float", width: 4),
            (name: "z", format: "r32float", width: 4),
        ],
        exports: ["y", "z"],
        passes: [
            (name: "a", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "s.wgsl", entry: "m",
             uses: [StorageWrite("x")]),
            (name: "b", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "s.wgsl", entry: "m",
             uses: [Sampled("x"), StorageWrite("y")]),
            (name: "c", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "s.wgsl", entry: "m",
             uses: [StorageWrite("x")]),
            (name: "d", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "s.wgsl", entry: "m",
             uses: [Sampled("x"), StorageWrite("z")]),
        ],
    )"#;
    let plan = plan_of(src);
    let names: Vec<&str> = plan.passes.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["a", "b", "c", "d"]);
    let x = &plan.resources[0];
    assert_eq!(x.lifetime.map(|l| (l.first, l.last)), Some((0, 3)));
}

#[test]
fn independent_passes_keep_declaration_order_and_aliasing_reuses_slots() {
    let src = r#"(
        version: 1,
        textures: [
            (name: "t1", format: "rgba16float", width: 8, height: 8),
            (name: "t2", format: "rgba16float", width: 8, height: 8),
            (name: "t3", format: "rgba16float", width: 8, height: 8),
            (name: "out", format: "rgba16float", width: 8, height: 8),
        ],
        exports: ["out"],
        passes: [
            (name: "w1", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "s.wgsl", entry: "m",
             uses: [StorageWrite("t1")]),
            (name: "w2", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "s.wgsl", entry: "m",
             uses: [Sampled("t1"), StorageWrite("t2")]),
            (name: "w3", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "s.wgsl", entry: "m",
             uses: [Sampled("t2"), StorageWrite("t3")]),
            (name: "w4", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "s.wgsl", entry: "m",
             uses: [Sampled("t3"), StorageWrite("out")]),
        ],
    )"#;
    let plan = plan_of(src);
    // t1 [0,1] and t3 [2,3] share a slot; t2 [1,2] overlaps both; out has its own.
    let slot = |i: usize| plan.resources[i].placement;
    assert_eq!(slot(0), slot(2));
    assert_ne!(slot(0), slot(1));
    assert_eq!(plan.texture_slots.len(), 3);
    let one = 8 * 8 * 8;
    assert_eq!(plan.memory.requested_bytes, 4 * one);
    assert_eq!(plan.memory.allocated_bytes, 3 * one);
    assert_eq!(plan.memory.peak_live_bytes, 3 * one);
}

#[test]
fn a_producer_declared_after_its_consumer_runs_just_before_it() {
    // `late` (declared last, as a subgraph's passes are) feeds `first`; `other` and `more`
    // are independent. Taking ready passes by declaration alone would run other, more,
    // late, first and keep `early` alive across them; late goes where first needs it.
    let src = r#"(
        version: 1,
        textures: [
            (name: "early", format: "rgba16float", width: 8, height: 8),
            (name: "side", format: "rgba16float", width: 8, height: 8),
            (name: "out", format: "rgba16float", width: 8, height: 8),
            (name: "out2", format: "rgba16float", width: 8, height: 8),
        ],
        exports: ["out", "out2"],
        passes: [
            (name: "first", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "s.wgsl", entry: "m",
             uses: [Sampled("early"), StorageWrite("out")]),
            (name: "other", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "s.wgsl", entry: "m",
             uses: [StorageWrite("side")]),
            (name: "more", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "s.wgsl", entry: "m",
             uses: [Sampled("side"), StorageWrite("out2")]),
            (name: "late", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "s.wgsl", entry: "m",
             uses: [StorageWrite("early")]),
        ],
    )"#;
    let plan = plan_of(src);
    let order: Vec<&str> = plan.passes.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(order, ["late", "first", "other", "more"]);
    // `early` dies at `first` and `side` is born after it: one slot serves both.
    assert_eq!(plan.resources[0].placement, plan.resources[1].placement);
    // The same when everything feeds a pass declared before all of them (a host graph's
    // tonemap reading a subgraph's export): the order among the producers still holds.
    let shown = src
        .replace(r#"exports: ["out", "out2"],"#, r#"exports: ["shown"],"#)
        .replace(
            r#"(name: "out2", format: "rgba16float", width: 8, height: 8),"#,
            r#"(name: "out2", format: "rgba16float", width: 8, height: 8),
            (name: "shown", format: "rgba16float", width: 8, height: 8),"#,
        )
        .replace(
            "passes: [\n",
            r#"passes: [
            (name: "show", kind: Compute(dispatch: Groups(1, 1, 1)), shader: "s.wgsl", entry: "m",
             uses: [Sampled("out"), Sampled("out2"), StorageWrite("shown")]),
"#,
        );
    let plan = plan_of(&shown);
    let order: Vec<&str> = plan.passes.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(order, ["late", "first", "other", "more", "show"]);
}
