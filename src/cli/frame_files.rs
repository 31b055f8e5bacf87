//! The files a frame is made of and the variant it runs: what `render` and `view` share.

use clap::Args;
use std::path::PathBuf;

/// Scene, host graph, shader root and variant; every one has a default.
#[derive(Args, Debug, Clone)]
pub struct FrameFiles {
    /// Scene file (RON).
    #[arg(long, default_value = "graphs/scenes/spot_colonnade.ron")]
    pub scene: PathBuf,
    /// Host graph file.
    #[arg(long, default_value = "graphs/frame.ron")]
    pub graph: PathBuf,
    /// Directory the graph's shader paths are relative to.
    #[arg(long, default_value = "shaders")]
    pub shaders: PathBuf,
    /// Variant (brute_force, epipolar_no_trees, epipolar, ..._uncolored, froxel,
    /// froxel_temporal, march, march_half, march_jittered); default epipolar, brute_force where
    /// it does not run.
    #[arg(long)]
    pub variant: Option<String>,
}
