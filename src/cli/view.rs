//! `epigraph view`: the scene in a window with the overlay and live editing; with
//! `--frames` or `--script` a bounded run that can write screenshots (tests, CI).

use super::frame_files::FrameFiles;
use super::graph_args::ParamArgs;
use super::numbers::at_least_one;
use clap::Args;
use epigraph_viewer::ViewOptions;
use std::path::PathBuf;

/// Arguments of `epigraph view`; the defaults are `render`'s.
#[derive(Args, Debug, Clone)]
pub struct ViewArgs {
    /// Scene, graph, shaders and variant.
    #[command(flatten)]
    pub files: FrameFiles,
    /// Profile, window size (default: the profile's, else 640x360) and overrides.
    #[command(flatten)]
    pub params: ParamArgs,
    /// Frames to render, then exit (after the last screenshot).
    #[arg(long, value_parser = at_least_one)]
    pub frames: Option<usize>,
    /// PNG of the last frame, written at exit.
    #[arg(long, value_name = "FILE.png")]
    pub screenshot: Option<PathBuf>,
    /// RON script of steps at given frames (docs/viewer.md); the run ends after the last.
    #[arg(long, value_name = "FILE.ron")]
    pub script: Option<PathBuf>,
    /// Show the overlay in screenshots (it is hidden there otherwise).
    #[arg(long)]
    pub overlay: bool,
    /// Run each frame to completion (`run_frame`) instead of the pipelined loop.
    #[arg(long)]
    pub blocking: bool,
    /// Print the frames per second of the run at exit (and present without vsync).
    #[arg(long)]
    pub fps_report: bool,
}

/// Runs the viewer; the error text is positioned where the input is at fault.
pub fn run(args: &ViewArgs) -> Result<(), String> {
    // The profile is applied by the viewer (it can switch it); here only `--set` and `--size`.
    let only = |size: Option<String>, set: Vec<String>| ParamArgs {
        profile: None,
        profiles: args.params.profiles.clone(),
        size,
        set,
    };
    let overrides = only(None, args.params.set.clone())
        .params()
        .map_err(|e| e.to_string())?;
    let sized = only(args.params.size.clone(), Vec::new())
        .params()
        .map_err(|e| e.to_string())?;
    let size = match (sized.get("screen.w"), sized.get("screen.h")) {
        (Some(w), Some(h)) => Some([w as u32, h as u32]),
        _ => None,
    };
    epigraph_viewer::run(ViewOptions {
        scene: args.files.scene.clone(),
        graph: args.files.graph.clone(),
        shaders: args.files.shaders.clone(),
        profiles: args.params.profiles.clone(),
        profile: args.params.profile.clone(),
        variant: args.files.variant.clone(),
        size,
        overrides,
        frames: args.frames,
        screenshot: args.screenshot.clone(),
        script: args.script.clone(),
        overlay: args.overlay,
        blocking: args.blocking,
        fps_report: args.fps_report,
    })
}
