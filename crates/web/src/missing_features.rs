//! The error a page shows when a graph needs device features the browser's adapter lacks:
//! named after the graph and the pass the frame would stop at, instead of a blank canvas.

use epigraph_graph::plan::{Features, Plan};
use std::path::Path;

/// `None` when `adapter` has every feature `plan` needs; else the error, naming the graph,
/// the adapter, the missing features (wgpu's names, as graph files spell them) and the
/// first pass of the frame, which cannot be built without them.
pub fn missing_features(
    graph: &Path,
    plan: &Plan,
    adapter_name: &str,
    adapter: Features,
) -> Option<String> {
    let missing = plan.features - adapter;
    if missing.is_empty() {
        return None;
    }
    let names: Vec<String> = missing
        .iter_names()
        .map(|(name, _)| name.to_ascii_lowercase())
        .collect();
    let first_pass = plan
        .passes
        .first()
        .map_or("(none)".to_owned(), |p| format!("`{}`", p.name));
    Some(format!(
        "graph {}: the browser's WebGPU adapter {adapter_name:?} lacks features the graph \
         needs: {}; the frame cannot start (its first pass is {first_pass})",
        graph.display(),
        names.join(", ")
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    const GRAPH: &str = r#"(
        version: 1,
        features: ["polygon_mode_line"],
        textures: [(name: "out", format: "rgba8unorm", width: 4, height: 4)],
        exports: ["out"],
        passes: [(name: "fill", kind: Compute(dispatch: Groups(1, 1, 1)),
                  shader: "fill.wgsl", entry: "main", uses: [StorageWrite("out")])],
    )"#;

    fn plan() -> Plan {
        let desc = epigraph_graph::load_str(Path::new("lines.ron"), GRAPH).expect("loads");
        epigraph_graph::compile(&desc, &Default::default()).expect("compiles")
    }

    #[test]
    fn a_missing_feature_names_graph_feature_and_pass() {
        let err = missing_features(
            Path::new("graphs/lines.ron"),
            &plan(),
            "swiftshader",
            Features::TIMESTAMP_QUERY,
        )
        .expect("an error");
        assert!(err.starts_with("graph graphs/lines.ron:"), "{err}");
        assert!(err.contains("polygon_mode_line"), "{err}");
        assert!(err.contains("\"swiftshader\""), "{err}");
        assert!(err.contains("first pass is `fill`"), "{err}");
    }

    #[test]
    fn an_adapter_with_the_features_passes() {
        let features = Features::POLYGON_MODE_LINE | Features::TIMESTAMP_QUERY;
        assert_eq!(
            missing_features(Path::new("g.ron"), &plan(), "a", features),
            None
        );
    }
}
