//! What can go wrong driving a frame; every variant names what is wrong and where.

use epigraph_graph::Errors;
use epigraph_resources::{ExecError, GpuError};

use super::super::epipolar::EpipolarError;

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
    Epipolar(#[from] EpipolarError),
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
    /// A transient shares its texture with a later resident, so its contents are gone.
    #[error("`{name}` cannot be read after the frame: its texture slot was reused by `{by}`")]
    Overwritten {
        /// The resource asked for.
        name: String,
        /// The later resident of its slot.
        by: String,
    },
}
