//! What an interactive host's frame is made of right now: files, profile, variant, screen and
//! the parameters set over the profile (by the host's controls or a script). The window viewer
//! and the web page share it.

use crate::driver::FrameSpec;
use crate::variant::Variant;
use epigraph_graph::ParamSet;
use std::path::PathBuf;

/// The screen when neither the host nor the profile gives one (as `render`).
pub const MODEST_SIZE: [u32; 2] = [640, 360];

/// Parameters the host sets itself, which its controls do not list: the screen's size and
/// the scene's buffer sizes.
pub const HOST_SET: [&str; 7] = [
    "screen.w",
    "screen.h",
    "primitives.bytes",
    "instances.bytes",
    "base_colors.size",
    "base_colors.layers",
    "blended_meshes",
];

/// The inputs a frame is compiled from; changed by the host's controls and its window.
#[derive(Debug, Clone)]
pub struct Settings {
    /// Scene file.
    pub scene: PathBuf,
    /// Host graph file.
    pub graph: PathBuf,
    /// Shader root.
    pub shaders: PathBuf,
    /// Profile file.
    pub profiles: PathBuf,
    /// Profile applied under the overrides.
    pub profile: Option<String>,
    /// Variant rendered.
    pub variant: &'static Variant,
    /// Screen size: the window's or canvas's size.
    pub screen: [u32; 2],
    /// Parameters set over the profile.
    pub overrides: ParamSet,
}

impl Settings {
    /// These settings with their first screen: `size`, else the profile's screen (under the
    /// overrides), else [`MODEST_SIZE`]; an error when the profile does not read.
    pub fn sized(mut self, size: Option<[u32; 2]>) -> Result<Settings, String> {
        let base = self.profile_params()?.merged(&self.overrides);
        self.screen = match (size, base.get("screen.w"), base.get("screen.h")) {
            (Some(size), _, _) => size,
            (None, Some(w), Some(h)) => [w as u32, h as u32],
            _ => MODEST_SIZE,
        };
        Ok(self)
    }

    /// The profile's parameters, empty without one.
    fn profile_params(&self) -> Result<ParamSet, String> {
        match &self.profile {
            Some(name) => ParamSet::profile(&self.profiles, name).map_err(|e| e.to_string()),
            None => Ok(ParamSet::default()),
        }
    }

    /// The frame to compile: the profile, the overrides, then the screen.
    pub fn spec(&self) -> Result<FrameSpec, String> {
        let params = self
            .profile_params()?
            .merged(&self.overrides)
            .with("screen.w", f64::from(self.screen[0]))
            .with("screen.h", f64::from(self.screen[1]));
        Ok(FrameSpec {
            graph: self.graph.clone(),
            shader_root: self.shaders.clone(),
            variant: self.variant,
            params,
            limits: None,
        })
    }

    /// The profile names of the profile file (empty when it does not read).
    pub fn profile_names(&self) -> Vec<String> {
        ParamSet::profile_names(&self.profiles).unwrap_or_default()
    }
}
