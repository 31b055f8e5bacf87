//! The error a page shows when a graph needs device features the browser's adapter lacks:
//! the graph's `features` entry at its `file:line:column`, the adapter and the pass the frame
//! would stop at, instead of a blank canvas. Checked on the loaded graph, before the plan is
//! compiled or a device is asked for.

use epigraph_graph::plan::Features;
use epigraph_graph::GraphDesc;

/// `None` when `adapter` has every feature `desc` (with its subgraphs) declares; else one line
/// per missing feature: where the graph declares it, the adapter, and the graph's first pass.
pub fn missing_features(desc: &GraphDesc, adapter_name: &str, adapter: Features) -> Option<String> {
    let offered: Vec<String> = adapter
        .iter_names()
        .map(|(name, _)| name.to_ascii_lowercase())
        .collect();
    let first_pass = desc
        .passes
        .first()
        .map_or("(none)".to_owned(), |p| format!("`{}`", p.name.value));
    let lines: Vec<String> = desc
        .features
        .iter()
        .filter(|f| !offered.contains(&f.value))
        .map(|f| {
            format!(
                "{}: graph {} needs the feature `{}`, which the browser's WebGPU adapter \
                 {adapter_name:?} lacks; the frame cannot start (its first pass is {first_pass})",
                f.location,
                desc.file.display(),
                f.value
            )
        })
        .collect();
    (!lines.is_empty()).then(|| lines.join("\n"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    const GRAPH: &str = r#"(
        version: 1,
        features: ["float32_filterable", "polygon_mode_line"],
        textures: [(name: "out", format: "rgba8unorm", width: 4, height: 4)],
        exports: ["out"],
        passes: [(name: "fill", kind: Compute(dispatch: Groups(1, 1, 1)),
                  shader: "fill.wgsl", entry: "main", uses: [StorageWrite("out")])],
    )"#;

    fn desc() -> GraphDesc {
        epigraph_graph::load_str(Path::new("graphs/lines.ron"), GRAPH).expect("loads")
    }

    #[test]
    fn a_missing_feature_names_graph_feature_and_pass() {
        let offered = Features::TIMESTAMP_QUERY | Features::FLOAT32_FILTERABLE;
        let err = missing_features(&desc(), "swiftshader", offered).expect("an error");
        assert!(err.starts_with("graphs/lines.ron:3:"), "{err}");
        assert!(
            err.contains("graph graphs/lines.ron needs the feature `polygon_mode_line`"),
            "{err}"
        );
        assert!(err.contains("\"swiftshader\""), "{err}");
        assert!(err.contains("first pass is `fill`"), "{err}");
        assert!(!err.contains("float32_filterable"), "{err}");
    }

    #[test]
    fn an_adapter_with_the_features_passes() {
        let offered = Features::POLYGON_MODE_LINE | Features::FLOAT32_FILTERABLE;
        assert_eq!(missing_features(&desc(), "a", offered), None);
    }
}
