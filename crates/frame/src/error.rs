//! What can go wrong driving a frame; every variant names what is wrong and where.

use epigraph_graph::Errors;
use epigraph_passes_scatter::epipolar::EpipolarError;
use epigraph_resources::{ExecError, GpuError};

/// A frame could not be set up, run or read back.
#[derive(Debug, thiserror::Error)]
pub enum FrameError {
    /// The scene, graph or profile file is wrong (positioned messages).
    #[error("{0}")]
    Graph(#[from] Errors),
    /// No usable adapter.
    #[error("{0}")]
    Gpu(#[from] GpuError),
    /// The executor rejected the plan or a frame failed.
    #[error("{0}")]
    Exec(#[from] ExecError),
    /// The compiled parameters do not make an epipolar configuration.
    #[error("epipolar parameters: {0}")]
    Params(#[from] PlanParamsError),
    /// `--variant` names no variant.
    #[error("unknown variant `{name}`; expected one of: {known}")]
    UnknownVariant {
        /// The name as given.
        name: String,
        /// Every variant name.
        known: String,
    },
    /// The graph lacks something the driver reads.
    #[error("{graph}: the graph has no {what} `{name}` (a host graph like graphs/frame.ron is expected)")]
    MissingInGraph {
        /// The graph file.
        graph: String,
        /// What kind of thing (resource, parameter).
        what: &'static str,
        /// Its name.
        name: String,
    },
    /// A new state of the scene implies other graph parameters than the plan was compiled
    /// for.
    #[error("the scene's `{name}` changes from {from} to {to}: that needs another plan (recompile instead of moving the scene)")]
    SceneNeedsPlan {
        /// The parameter (or `primitives`, their count).
        name: String,
        /// The plan's value.
        from: f64,
        /// The new scene's.
        to: f64,
    },
    /// A moved camera or light the scene cannot take (a surface too near the light for its
    /// shadow map's depth); the view before the move stays.
    #[error("the moved view: {0}")]
    View(String),
    /// A transient shares its texture with a later resident, so its contents are gone.
    #[error("`{name}` cannot be read after the frame: its texture slot was reused by `{by}`")]
    Overwritten {
        /// The resource asked for.
        name: String,
        /// The later resident of its slot.
        by: String,
    },
}

/// The compiled plan's parameters do not fill the `epipolar` block.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanParamsError {
    /// A graph parameter the block needs is not in the plan.
    #[error("graph parameter `{name}` is missing")]
    MissingParam {
        /// Parameter name.
        name: &'static str,
    },
    /// A count that is not a whole non-negative number.
    #[error("graph parameter `{name}` = {value}: expected a whole count")]
    NotACount {
        /// Parameter name.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// `minmax_build` names no build.
    #[error("minmax_build = {0}: expected 0 (one dispatch), 1 (fragment per level) or 2 (compute per level)")]
    TreeBuild(f64),
    /// The values make no configuration or tree the kernels can run.
    #[error("{0}")]
    Epipolar(#[from] EpipolarError),
}
