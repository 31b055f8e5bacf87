//! What the frame is made of right now: files, profile, variant, screen and the parameters
//! set over the profile (by `--set`, the overlay or a script).

use crate::options::ViewOptions;
use epigraph_frame::{FrameSpec, Variant};
use epigraph_graph::ParamSet;
use std::path::PathBuf;

/// The screen when neither `--size` nor the profile gives one (as `render`).
pub const MODEST_SIZE: [u32; 2] = [640, 360];

/// The inputs a frame is compiled from; changed by the overlay, scripts and the window.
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
    /// Screen size: the window's inner size.
    pub screen: [u32; 2],
    /// Parameters set over the profile.
    pub overrides: ParamSet,
}

impl Settings {
    /// The settings `options` start with: the window size is `--size`, else the profile's
    /// screen, else [`MODEST_SIZE`].
    pub fn new(options: &ViewOptions) -> Result<Settings, String> {
        let variant = Variant::by_name(options.variant.as_deref().unwrap_or("epipolar"))
            .map_err(|e| e.to_string())?;
        let mut settings = Settings {
            scene: options.scene.clone(),
            graph: options.graph.clone(),
            shaders: options.shaders.clone(),
            profiles: options.profiles.clone(),
            profile: options.profile.clone(),
            variant,
            screen: MODEST_SIZE,
            overrides: options.overrides.clone(),
        };
        let base = settings.profile_params()?.merged(&settings.overrides);
        settings.screen = match (options.size, base.get("screen.w"), base.get("screen.h")) {
            (Some(size), _, _) => size,
            (None, Some(w), Some(h)) => [w as u32, h as u32],
            _ => MODEST_SIZE,
        };
        Ok(settings)
    }

    /// The profile's parameters, empty without one.
    fn profile_params(&self) -> Result<ParamSet, String> {
        match &self.profile {
            Some(name) => ParamSet::profile(&self.profiles, name).map_err(|e| e.to_string()),
            None => Ok(ParamSet::default()),
        }
    }

    /// The frame to compile: the profile, the overrides, then the window's size.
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
