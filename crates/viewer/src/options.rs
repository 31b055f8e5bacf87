//! What `epigraph view` was asked to show and how to run.

use epigraph_graph::ParamSet;
use std::path::PathBuf;

/// Every input of a viewer run; the CLI fills it from its arguments.
#[derive(Debug, Clone)]
pub struct ViewOptions {
    /// Scene file (RON).
    pub scene: PathBuf,
    /// Host graph file.
    pub graph: PathBuf,
    /// Directory the graph's shader paths are relative to.
    pub shaders: PathBuf,
    /// Profile file.
    pub profiles: PathBuf,
    /// Profile applied first, if any.
    pub profile: Option<String>,
    /// Variant name; `None`: epipolar.
    pub variant: Option<String>,
    /// Window (and screen) size; `None`: the profile's, else 640x360.
    pub size: Option<[u32; 2]>,
    /// `--set` overrides, applied over the profile.
    pub overrides: ParamSet,
    /// Frames to render before exiting; `None`: until the window is closed.
    pub frames: Option<usize>,
    /// PNG written from the last frame.
    pub screenshot: Option<PathBuf>,
    /// A RON script of steps run at given frames.
    pub script: Option<PathBuf>,
    /// Show the overlay in screenshots too.
    pub overlay: bool,
    /// Run each frame with `run_frame` (waiting for it) instead of the pipelined loop.
    pub blocking: bool,
    /// Print frames per second at exit.
    pub fps_report: bool,
}
